#ifndef mbshell_tests_h
#define mbshell_tests_h

// Shared helpers of the test programs: a check that makes the test fail
// (non-zero exit, message in the output) and the Case I scales.

#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/constitutive_laws.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#define MBSHELL_CHECK(condition, message)                                  \
  do                                                                       \
    {                                                                      \
      if (!(condition))                                                    \
        {                                                                  \
          std::cout << "CHECK FAILED: " << #condition << " -- " << message \
                    << std::endl;                                          \
          std::exit(1);                                                    \
        }                                                                  \
    }                                                                      \
  while (false)

/**
 * The golden output of a test ("output", compared with name.output). Its
 * first line states the tolerances, relative and absolute, within which
 * numdiff accepts a number of it (a number passes if it is within either);
 * tests/numdiff_with_tolerance.sh reads them from the stored file.
 */
inline std::ofstream
golden_output(const double relative, const double absolute)
{
  std::ofstream out("output");
  out << "numdiff tolerance: relative " << relative << " absolute " << absolute
      << std::endl;
  out.precision(8);
  return out;
}

#endif
