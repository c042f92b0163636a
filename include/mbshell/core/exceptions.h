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
