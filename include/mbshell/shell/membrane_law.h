#ifndef mbshell_shell_membrane_law_h
#define mbshell_shell_membrane_law_h

#include <mbshell/shell/membrane_laws/hookean.h>
#include <mbshell/shell/membrane_laws/mooney_rivlin.h>
#include <mbshell/shell/membrane_laws/skalak.h>

#include <variant>

namespace mbshell
{
  namespace shell
  {
    /**
     * The membrane laws. A law is a struct in membrane_laws/ with a name, a
     * formula for the parameter documentation, its dimensionless constants
     * (constants(): entries of the Case subsection) and the energy per
     * reference area W(G, lambda_s, lambda_p) as a template over the number
     * type (the shell differentiates it automatically); adding it to this
     * list is its registration (shell/law_parameters.h reads it).
     */
    using MembraneLaw = std::variant<MooneyRivlin, Hookean, Skalak>;

    /// Membrane energy per unit reference area; G is the dimensionless area
    /// dilatation modulus.
    template <typename Number>
    Number
    membrane_energy(const MembraneLaw &law,
                    const double       G,
                    const Number      &ls,
                    const Number      &lp)
    {
      return std::visit(
        [&](const auto &l) -> Number { return l.energy(G, ls, lp); }, law);
    }

    /// Principal elastic tensions per current length, tau_s = (1/lp) dW/dls
    /// and tau_p = (1/ls) dW/dlp, by forward differentiation of the energy.
    void
    membrane_tensions(const MembraneLaw &law,
                      const double       G,
                      const double       ls,
                      const double       lp,
                      double            &tau_s,
                      double            &tau_p);

  } // namespace shell
} // namespace mbshell

#endif
