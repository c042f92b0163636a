#ifndef mbshell_shell_bending_laws_quadratic_h
#define mbshell_shell_bending_laws_quadratic_h

#include <mbshell/shell/law_constant.h>

#include <array>
#include <vector>

namespace mbshell
{
  namespace shell
  {
    /**
     * The stretches and the stretched curvatures at a point of the shell:
     * lk_s = lambda_s k_s and lk_p = lambda_p k_p (computed without 1/x, so
     * that they stay regular at the poles), and the reference curvatures.
     */
    template <typename Number>
    struct Deformation
    {
      Number lambda_s, lambda_p;
      Number lk_s, lk_p;
      double k_s0, k_p0;
    };

    /**
     * The quadratic bending law of doc/theory/model.md §3:
     * W_b = (K_B/2)(K_s^2 + K_p^2 + 2 nu K_s K_p) per unit reference area,
     * in the bending strains K = lambda k - k0. Its two readings
     * (doc/readings.md, doc/resonance.md) are switches: the strains k - k0,
     * and the energy per unit current area (times lambda_s lambda_p).
     */
    struct QuadraticBending
    {
      static constexpr const char *name = "quadratic";
      static constexpr const char *formula =
        "W_b = (kb/2)(K_s^2 + K_p^2 + 2 nu K_s K_p) in the bending strains "
        "K = lambda k - k0 (model.md)";

      double nu                       = 0.8;
      bool   stretched_curvature      = true;
      bool   bending_per_current_area = false;

      std::vector<LawConstant>
      constants()
      {
        return {{"Bending Poisson ratio nu",
                 &nu,
                 "Poisson ratio of the bending law.",
                 -1.,
                 1.},
                {"Bending strain lambda k - k0",
                 &stretched_curvature,
                 "true: the bending strains are lambda_s k_s - k_s0 and "
                 "lambda_p k_p - k_p0 (model.md); false: k - k0, the change "
                 "of curvature alone (a reading studied in "
                 "doc/resonance.md)."},
                {"Bending energy per current area",
                 &bending_per_current_area,
                 "false: the bending energy is per unit reference area "
                 "(model.md); true: per unit current area, i.e. multiplied "
                 "by lambda_s lambda_p (a reading, doc/readings.md)."}};
      }

      /// The bending strains (K_s, K_p).
      template <typename Number>
      std::array<Number, 2>
      strains(const Deformation<Number> &d) const
      {
        if (stretched_curvature)
          {
            const Number K_s = d.lk_s - d.k_s0, K_p = d.lk_p - d.k_p0;
            return {{K_s, K_p}};
          }
        const Number K_s = d.lk_s / d.lambda_s - d.k_s0;
        const Number K_p = d.lk_p / d.lambda_p - d.k_p0;
        return {{K_s, K_p}};
      }

      /// Energy per unit reference area in the strains of strains().
      template <typename Number>
      Number
      energy(const double  K_B,
             const Number &lambda_s,
             const Number &lambda_p,
             const Number &K_s,
             const Number &K_p) const
      {
        const Number W =
          0.5 * K_B * (K_s * K_s + K_p * K_p + 2. * nu * K_s * K_p);
        if (bending_per_current_area)
          return W * lambda_s * lambda_p;
        return W;
      }
    };
  } // namespace shell
} // namespace mbshell

#endif
