#ifndef mbshell_dynamics_settling_monitor_h
#define mbshell_dynamics_settling_monitor_h

// The termination criterion of Forcing/Duration in periods = until
// settled (core/settling.h): a postprocessor that a DynamicRun holds first
// when its forcing asks for it (not a registered output: it writes no
// file).

#include <mbshell/dynamics/postprocessor.h>

#include <memory>

namespace mbshell
{
  namespace dynamics
  {
    class DynamicRun;

    std::unique_ptr<Postprocessor>
    make_settling_monitor(const DynamicRun &run);
  } // namespace dynamics
} // namespace mbshell

#endif
