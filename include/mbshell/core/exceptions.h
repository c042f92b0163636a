#ifndef mbshell_core_exceptions_h
#define mbshell_core_exceptions_h

#include <stdexcept>
#include <string>

namespace mbshell
{
  /// A parameter has a value outside what the program accepts.
  class BadParameter : public std::runtime_error
  {
  public:
    BadParameter(const std::string &name,
                 const std::string &value,
                 const std::string &allowed)
      : std::runtime_error("parameter '" + name + "' = '" + value +
                           "' is not allowed: " + allowed)
    {
    }
  };

  /// A subsection's Initial step must lie between its Minimum step and its
  /// Maximum step (continuation and time stepping alike).
  inline void
  check_initial_step(const std::string &subsection,
                     const double       minimum,
                     const double       initial,
                     const double       maximum)
  {
    if (!(minimum <= initial && initial <= maximum))
      throw BadParameter(subsection + "/Initial step",
                         std::to_string(initial),
                         "a value between Minimum step (" +
                           std::to_string(minimum) + ") and Maximum step (" +
                           std::to_string(maximum) + ")");
  }

  /// A solver could not continue (Newton divergence, step too small, ...).
  class SolverFailure : public std::runtime_error
  {
  public:
    explicit SolverFailure(const std::string &diagnosis)
      : std::runtime_error(diagnosis)
    {
    }
  };
} // namespace mbshell

#endif
