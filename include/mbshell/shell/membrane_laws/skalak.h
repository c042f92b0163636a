#ifndef mbshell_shell_membrane_laws_skalak_h
#define mbshell_shell_membrane_laws_skalak_h

#include <mbshell/shell/law_constant.h>

#include <vector>

namespace mbshell
{
  namespace shell
  {
    /**
     * The Skalak membrane (Skalak, Tozeren, Zarda & Chien 1973, the law of
     * red-cell and capsule membranes): W = (G_s/4)(I1^2 + 2 I1 - 2 I2 +
     * C I2^2) with I1 = ls^2 + lp^2 - 2, I2 = ls^2 lp^2 - 1. Its small-strain
     * shear modulus is G_s and its area modulus G_s (1 + 2C); G_s =
     * G/(1 + 2C) keeps the area modulus chi of the other laws, and C = 1 the
     * shear modulus chi/3 of Mooney-Rivlin. Unlike Mooney-Rivlin it
     * stiffens under area dilatation, the more the larger C.
     */
    struct Skalak
    {
      static constexpr const char *name = "Skalak";
      static constexpr const char *formula =
        "W = (G_s/4)(I1^2 + 2 I1 - 2 I2 + C I2^2), I1 = ls^2 + lp^2 - 2, "
        "I2 = (ls lp)^2 - 1, G_s = chi/(1 + 2C)";

      double C = 1.;

      std::vector<LawConstant>
      constants()
      {
        return {{"Skalak constant C",
                 &C,
                 "Area stiffness of the Skalak law against its shear "
                 "stiffness: area modulus chi, shear modulus chi/(1+2C).",
                 0.}};
      }

      template <typename Number>
      Number
      energy(const double G, const Number &ls, const Number &lp) const
      {
        const Number I1 = ls * ls + lp * lp - 2.;
        const Number I2 = ls * ls * lp * lp - 1.;
        return (G / (4. * (1. + 2. * C))) *
               (I1 * I1 + 2. * I1 - 2. * I2 + C * I2 * I2);
      }
    };
  } // namespace shell
} // namespace mbshell

#endif
