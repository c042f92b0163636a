#ifndef mbshell_shell_constitutive_laws_h
#define mbshell_shell_constitutive_laws_h

#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/membrane_law.h>

#include <cmath>

namespace mbshell
{
  namespace shell
  {
    /**
     * Shell material constants in dimensionless form (model.md §3).
     * G is the area dilatation modulus of the membrane law; inv_Re_s and
     * inv_Re_sh are 1/Re_s and 1/Re_sh (zero: inviscid shell).
     */
    struct ShellMaterial
    {
      MembraneLaw membrane;
      double      G         = 0.;
      double      K_B       = 0.;
      double      nu        = 0.;
      double      inv_We    = 0.;
      double      inv_Re_s  = 0.;
      double      inv_Re_sh = 0.;
      /// Bending strains lambda k - k0 (true) or k - k0 (false).
      bool stretched_curvature = true;
      /// Bending energy per current area (times lambda_s lambda_p).
      bool bending_per_current_area = false;
    };

    /// The dimensionless material of a physical case with its membrane law.
    inline ShellMaterial
    material_from_scales(const Scales &s, const MembraneLaw &membrane)
    {
      ShellMaterial m;
      m.membrane                 = membrane;
      m.G                        = s.G;
      m.K_B                      = s.K_B;
      m.nu                       = s.poisson_nu;
      m.inv_We                   = 1. / s.We;
      m.inv_Re_s                 = 1. / s.Re_s;
      m.inv_Re_sh                = 1. / s.Re_sh;
      m.stretched_curvature      = s.stretched_curvature;
      m.bending_per_current_area = s.bending_per_current_area;
      return m;
    }

    /// Bending energy per unit reference area.
    template <typename Number>
    Number
    bending_energy(const ShellMaterial &m, const Number &Ks, const Number &Kp)
    {
      return 0.5 * m.K_B * (Ks * Ks + Kp * Kp + 2. * m.nu * Ks * Kp);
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
