#ifndef mbshell_shell_constitutive_laws_h
#define mbshell_shell_constitutive_laws_h

#include <mbshell/core/physical_parameters.h>

#include <cmath>

namespace mbshell
{
  namespace shell
  {
    /**
     * Shell material constants in dimensionless form (model.md §3).
     * inv_Re_s and inv_Re_sh are 1/Re_s and 1/Re_sh (zero: inviscid shell).
     */
    struct ShellMaterial
    {
      double G          = 0.;
      double softness_b = 0.;
      double K_B        = 0.;
      double nu         = 0.;
      double inv_We     = 0.;
      double inv_Re_s   = 0.;
      double inv_Re_sh  = 0.;
      /// Bending strains lambda k - k0 (true) or k - k0 (false).
      bool stretched_curvature = true;
      /// Hookean (St Venant-Kirchhoff) membrane instead of Mooney-Rivlin.
      bool   hookean_membrane = false;
      double membrane_nu      = 0.5;
      /// Bending energy per current area (times lambda_s lambda_p).
      bool bending_per_current_area = false;
    };

    /// The dimensionless material of a physical case.
    inline ShellMaterial
    material_from_scales(const Scales &s)
    {
      ShellMaterial m;
      m.G                        = s.G;
      m.softness_b               = s.softness_b;
      m.K_B                      = s.K_B;
      m.nu                       = s.poisson_nu;
      m.inv_We                   = 1. / s.We;
      m.inv_Re_s                 = 1. / s.Re_s;
      m.inv_Re_sh                = 1. / s.Re_sh;
      m.stretched_curvature      = s.stretched_curvature;
      m.hookean_membrane         = s.hookean_membrane;
      m.membrane_nu              = s.membrane_nu;
      m.bending_per_current_area = s.bending_per_current_area;
      return m;
    }

    /// Membrane energy per unit reference area.
    template <typename Number>
    Number
    membrane_energy(const ShellMaterial &m, const Number &ls, const Number &lp)
    {
      if (m.hookean_membrane)
        {
          // Same small-strain area modulus as Mooney-Rivlin: 2 G e^2 under
          // an equibiaxial strain e.
          const Number Es = 0.5 * (ls * ls - 1.);
          const Number Ep = 0.5 * (lp * lp - 1.);
          return (m.G / (1. + m.membrane_nu)) *
                 (Es * Es + 2. * m.membrane_nu * Es * Ep + Ep * Ep);
        }
      const Number J2 = ls * ls * lp * lp;
      const Number I1 = ls * ls + lp * lp + 1. / J2;
      const Number I2 = J2 + 1. / (ls * ls) + 1. / (lp * lp);
      return (m.G / 6.) *
             ((1. - m.softness_b) * (I1 - 3.) + m.softness_b * (I2 - 3.));
    }

    /// Principal elastic tensions per current length,
    /// tau_s = (1/lp) dW/dls, tau_p = (1/ls) dW/dlp.
    inline void
    membrane_tensions(const ShellMaterial &m,
                      const double         ls,
                      const double         lp,
                      double              &tau_s,
                      double              &tau_p)
    {
      if (m.hookean_membrane)
        {
          const double Es = 0.5 * (ls * ls - 1.);
          const double Ep = 0.5 * (lp * lp - 1.);
          const double c  = 2. * m.G / (1. + m.membrane_nu);
          tau_s           = c * (Es + m.membrane_nu * Ep) * ls / lp;
          tau_p           = c * (Ep + m.membrane_nu * Es) * lp / ls;
          return;
        }
      const double b      = m.softness_b;
      const double dI1_ds = 2. * ls - 2. / (ls * ls * ls * lp * lp);
      const double dI2_ds = 2. * ls * lp * lp - 2. / (ls * ls * ls);
      const double dI1_dp = 2. * lp - 2. / (lp * lp * lp * ls * ls);
      const double dI2_dp = 2. * lp * ls * ls - 2. / (lp * lp * lp);
      tau_s               = (m.G / 6.) * ((1. - b) * dI1_ds + b * dI2_ds) / lp;
      tau_p               = (m.G / 6.) * ((1. - b) * dI1_dp + b * dI2_dp) / ls;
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
