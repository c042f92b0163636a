#ifndef mbshell_shell_membrane_laws_hookean_h
#define mbshell_shell_membrane_laws_hookean_h

#include <mbshell/shell/law_constant.h>

#include <vector>

namespace mbshell
{
  namespace shell
  {
    /**
     * A two-dimensional St Venant-Kirchhoff membrane (a reading,
     * doc/readings.md): W = G/(1+nu_m) (E_s^2 + 2 nu_m E_s E_p + E_p^2) in
     * the Green strains E = (lambda^2 - 1)/2, with the area modulus G of
     * Mooney-Rivlin and the shear modulus G (1-nu_m)/(1+nu_m).
     */
    struct Hookean
    {
      static constexpr const char *name = "Hookean";
      static constexpr const char *formula =
        "W = chi/(1+nu_m) (E_s^2 + 2 nu_m E_s E_p + E_p^2) in the Green "
        "strains E = (lambda^2-1)/2, shear modulus chi (1-nu_m)/(1+nu_m) (a "
        "reading, doc/readings.md)";

      double nu_m = 0.5;

      std::vector<LawConstant>
      constants()
      {
        return {{"Membrane Poisson ratio nu_m",
                 &nu_m,
                 "Poisson ratio of the Hookean membrane law (0.5: the "
                 "small-strain shear modulus of Mooney-Rivlin, chi/3).",
                 -0.99,
                 0.99}};
      }

      template <typename Number>
      Number
      energy(const double G, const Number &ls, const Number &lp) const
      {
        const Number Es = 0.5 * (ls * ls - 1.);
        const Number Ep = 0.5 * (lp * lp - 1.);
        return (G / (1. + nu_m)) * (Es * Es + 2. * nu_m * Es * Ep + Ep * Ep);
      }
    };
  } // namespace shell
} // namespace mbshell

#endif
