#ifndef mbshell_dynamics_postprocessors_postprocessor_files_h
#define mbshell_dynamics_postprocessors_postprocessor_files_h

// What every standard postprocessor's file includes: the run it observes,
// the registration, the checkpoint archives, and the path of an output.

#include <deal.II/base/numbers.h>
#include <deal.II/base/utilities.h>

#include <mbshell/core/checkpoint.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessor.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    /// NAME in the run's Output/Directory.
    inline std::string
    in_output_directory(const DynamicRun &run, const std::string &name)
    {
      return run.parameters().output.directory + "/" + name;
    }
  } // namespace dynamics
} // namespace mbshell

#endif
