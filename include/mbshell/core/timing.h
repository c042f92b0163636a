#ifndef mbshell_core_timing_h
#define mbshell_core_timing_h

#include <deal.II/base/timer.h>

#include <memory>
#include <string>

namespace mbshell
{
  /// A TimerOutput section for the lifetime of the result if a timer is
  /// given, nothing otherwise (timing is optional in the solvers).
  inline std::unique_ptr<dealii::TimerOutput::Scope>
  timed_section(dealii::TimerOutput *timer, const std::string &section)
  {
    return timer ?
             std::make_unique<dealii::TimerOutput::Scope>(*timer, section) :
             nullptr;
  }
} // namespace mbshell

#endif
