#ifndef mbshell_shell_membrane_law_h
#define mbshell_shell_membrane_law_h

#include <mbshell/shell/membrane_laws/hookean.h>
#include <mbshell/shell/membrane_laws/mooney_rivlin.h>
#include <mbshell/shell/membrane_laws/skalak.h>

#include <array>
#include <string>
#include <variant>

namespace dealii
{
  class ParameterHandler;
}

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
     * list is its registration.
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

    /// The name of a law, as in `Case/Membrane law`.
    std::string
    membrane_law_name(const MembraneLaw &law);

    /**
     * The membrane-law entries of the Case subsection: `Membrane law`, a
     * selection of the laws' names, and every law's constants. The
     * constants of the laws not selected must keep their defaults, since
     * they would be ignored.
     */
    struct MembraneLawParameters
    {
      MembraneLawParameters();

      /// Declares the entries in the Case subsection, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Throws BadParameter for a constant of another law than the
      /// selected one that is not at its default.
      void
      check() const;
      /// The selected law with its constants.
      MembraneLaw
      law() const;

      std::string name = MooneyRivlin::name;

    private:
      /// One instance of every law, holding the constants as read.
      std::array<MembraneLaw, std::variant_size_v<MembraneLaw>> laws;
    };
  } // namespace shell
} // namespace mbshell

#endif
