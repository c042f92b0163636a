#ifndef mbshell_shell_membrane_laws_membrane_constant_h
#define mbshell_shell_membrane_laws_membrane_constant_h

#include <limits>
#include <string>

namespace mbshell
{
  namespace shell
  {
    /// A dimensionless constant of a membrane law, read from its entry of
    /// the Case subsection (shell/membrane_law.h declares it).
    struct MembraneConstant
    {
      std::string entry;
      double     *value;
      std::string documentation;
      double      lower = -std::numeric_limits<double>::max();
      double      upper = std::numeric_limits<double>::max();
    };
  } // namespace shell
} // namespace mbshell

#endif
