#ifndef mbshell_shell_bending_law_h
#define mbshell_shell_bending_law_h

#include <mbshell/shell/bending_laws/quadratic.h>

#include <array>
#include <variant>

namespace mbshell
{
  namespace shell
  {
    /**
     * The bending laws. A law is a struct in bending_laws/ with a name, a
     * formula for the parameter documentation, its constants (constants():
     * entries of the Case subsection), its bending strains from the
     * stretches and stretched curvatures (strains()) and its energy per
     * reference area in them (energy(), a template over the number type: the
     * shell differentiates it automatically). Adding it to this list is its
     * registration (shell/law_parameters.h reads it).
     */
    using BendingLaw = std::variant<QuadraticBending>;

    /// The bending strains (K_s, K_p) of a law.
    template <typename Number>
    std::array<Number, 2>
    bending_strains(const BendingLaw &law, const Deformation<Number> &d)
    {
      return std::visit(
        [&](const auto &l) -> std::array<Number, 2> { return l.strains(d); },
        law);
    }

    /// Bending energy per unit reference area; K_B is the dimensionless
    /// bending modulus, K_s and K_p the law's strains.
    template <typename Number>
    Number
    bending_energy(const BendingLaw &law,
                   const double      K_B,
                   const Number     &lambda_s,
                   const Number     &lambda_p,
                   const Number     &K_s,
                   const Number     &K_p)
    {
      return std::visit(
        [&](const auto &l) -> Number {
          return l.energy(K_B, lambda_s, lambda_p, K_s, K_p);
        },
        law);
    }
  } // namespace shell
} // namespace mbshell

#endif
