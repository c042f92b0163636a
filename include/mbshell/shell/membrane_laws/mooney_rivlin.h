#ifndef mbshell_shell_membrane_laws_mooney_rivlin_h
#define mbshell_shell_membrane_laws_mooney_rivlin_h

#include <mbshell/shell/law_constant.h>

#include <vector>

namespace mbshell
{
  namespace shell
  {
    /**
     * The Mooney-Rivlin membrane of doc/theory/model.md §3, the law of the
     * reference study: W = (G/6)[(1-b)(I1-3) + b(I2-3)] with the invariants
     * of an incompressible sheet, I1 = ls^2 + lp^2 + 1/(ls lp)^2 and
     * I2 = (ls lp)^2 + 1/ls^2 + 1/lp^2. G is the area dilatation modulus
     * (W = 2 G e^2 under an equibiaxial strain e), G/3 the shear modulus.
     */
    struct MooneyRivlin
    {
      static constexpr const char *name = "Mooney-Rivlin";
      static constexpr const char *formula =
        "W = (chi/6)[(1-b)(I1-3) + b(I2-3)] (model.md)";

      double softness_b = 0.;

      std::vector<LawConstant>
      constants()
      {
        return {{"Mooney-Rivlin softness b",
                 &softness_b,
                 "b = 0 is neo-Hookean.",
                 0.,
                 1.}};
      }

      template <typename Number>
      Number
      energy(const double G, const Number &ls, const Number &lp) const
      {
        const Number J2 = ls * ls * lp * lp;
        const Number I1 = ls * ls + lp * lp + 1. / J2;
        const Number I2 = J2 + 1. / (ls * ls) + 1. / (lp * lp);
        return (G / 6.) *
               ((1. - softness_b) * (I1 - 3.) + softness_b * (I2 - 3.));
      }
    };
  } // namespace shell
} // namespace mbshell

#endif
