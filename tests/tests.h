#ifndef mbshell_tests_h
#define mbshell_tests_h

// Shared helpers of the test programs: a check that makes the test fail
// (non-zero exit, message in the output) and the Case I scales.

#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/constitutive_laws.h>

#include <cstdlib>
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

#endif
