#ifndef mbshell_shell_constitutive_laws_h
#define mbshell_shell_constitutive_laws_h

#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/bending_law.h>
#include <mbshell/shell/membrane_law.h>

#include <cmath>
#include <utility>

namespace mbshell
{
  namespace shell
  {
    /// The laws of a shell: its membrane and its bending.
    struct ShellLaws
    {
      ShellLaws(MembraneLaw membrane = MooneyRivlin(),
                BendingLaw  bending  = QuadraticBending())
        : membrane(std::move(membrane))
        , bending(std::move(bending))
      {
      }

      MembraneLaw membrane;
      BendingLaw  bending;
    };

    /**
     * Shell material in dimensionless form (model.md §3): the two laws
     * and the constants that scale them. G is the area dilatation modulus
     * of the membrane law, K_B the bending modulus of the bending law;
     * inv_Re_s and inv_Re_sh are 1/Re_s and 1/Re_sh (zero: inviscid shell).
     */
    struct ShellMaterial : ShellLaws
    {
      double G         = 0.;
      double K_B       = 0.;
      double inv_We    = 0.;
      double inv_Re_s  = 0.;
      double inv_Re_sh = 0.;
    };

    /// The dimensionless material of a physical case with its laws.
    inline ShellMaterial
    material_from_scales(const Scales &s, const ShellLaws &laws)
    {
      ShellMaterial m;
      static_cast<ShellLaws &>(m) = laws;
      m.G                         = s.G;
      m.K_B                       = s.K_B;
      m.inv_We                    = 1. / s.We;
      m.inv_Re_s                  = 1. / s.Re_s;
      m.inv_Re_sh                 = 1. / s.Re_sh;
      return m;
    }

    /**
     * Viscous membrane tensions (model.md §3) from the stretch rates:
     * tau_s^v = (1/Re_s + 1/Re_sh) r_s + (1/Re_s - 1/Re_sh) r_p, with the
     * rates of stretch r = dlambda/dt / lambda.
     */
    template <typename Number>
    void
    viscous_tensions(const ShellMaterial &m,
                     const Number        &rate_s,
                     const Number        &rate_p,
                     Number              &tau_s,
                     Number              &tau_p)
    {
      const double a = m.inv_Re_s + m.inv_Re_sh;
      const double c = m.inv_Re_s - m.inv_Re_sh;
      tau_s          = a * rate_s + c * rate_p;
      tau_p          = a * rate_p + c * rate_s;
    }

    /**
     * Dissipation potential per unit current area: its derivatives with
     * respect to the rates of stretch are the viscous tensions. This is the
     * hook of the dynamic solver: the viscous virtual work per reference
     * area, tau_s^v lp dls + tau_p^v ls dlp, is the variation of D ls lp
     * with respect to the rates (ls, lp held fixed).
     */
    template <typename Number>
    Number
    viscous_dissipation(const ShellMaterial &m,
                        const Number        &rate_s,
                        const Number        &rate_p)
    {
      const double a = m.inv_Re_s + m.inv_Re_sh;
      const double c = m.inv_Re_s - m.inv_Re_sh;
      return 0.5 * a * (rate_s * rate_s + rate_p * rate_p) +
             c * rate_s * rate_p;
    }
  } // namespace shell
} // namespace mbshell

#endif
