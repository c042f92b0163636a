#ifndef mbshell_shell_law_constant_h
#define mbshell_shell_law_constant_h

#include <limits>
#include <string>
#include <variant>

namespace mbshell
{
  namespace shell
  {
    /// A constant of a shell law (a number or a switch), read from its entry
    /// of the Case subsection (shell/law_parameters.h declares it). The
    /// bounds apply to a number.
    struct LawConstant
    {
      std::string                    entry;
      std::variant<double *, bool *> value;
      std::string                    documentation;
      double lower = -std::numeric_limits<double>::max();
      double upper = std::numeric_limits<double>::max();
    };
  } // namespace shell
} // namespace mbshell

#endif
