// Small-amplitude step response of the spherical model against the
// linearised formula of doc/theory/reduced-model.md,
//   x'' + 2 beta x' + omega0^2 x = 0,
//   omega0^2 = 3 gamma P_G0 - 2/We + 4 G,   beta = 2/Re + 2/Re_s,
// (Mooney-Rivlin: d tau/d lambda = 2 G at lambda = 1 for any softness b).
// The step eps = 1e-5 starts from the stress-free sphere; the damped
// frequency comes from the zero crossings of R - R_eq, the decay rate from
// the ratio of successive extrema, and omega0^2 = omega_d^2 + beta^2. The
// formula is written here independently of the code's tension evaluation.

#include <mbshell/core/physical_parameters.h>
#include <mbshell/reduced/spherical_bubble.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <iomanip>
#include <vector>

#include "../damped_fit.h"
#include "../tests.h"

using namespace mbshell;

namespace
{
  DampedFit
  fit_step_response(const reduced::SphericalBubble &bubble,
                    const double                    P_st,
                    const double                    eps)
  {
    Forcing forcing;
    forcing.type      = Forcing::Type::step;
    forcing.amplitude = eps;
    reduced::RadialIntegrator integ(bubble,
                                    forcing,
                                    P_st,
                                    reduced::RadialState());
    const double R_eq = bubble.equilibrium_radius(P_st * (1. + eps));
    // Samples of x = R - R_eq over a few damped periods.
    std::vector<double> t, x;
    for (unsigned int i = 0; i < 30000; ++i)
      {
        integ.advance_to(1e-3 * i);
        t.push_back(1e-3 * i);
        x.push_back(integ.state().R - R_eq);
      }
    const DampedFit fit = fit_damped_oscillation(t, x);
    MBSHELL_CHECK(fit.n_crossings >= 6 && fit.n_extrema >= 6,
                  "too few oscillations: " << fit.n_crossings);
    return fit;
  }
} // namespace

int
main()
{
  // The fitted frequency and decay rate to 1e-7 (the integrator runs at
  // 1e-11 local error; the fit's own errors are printed).
  std::ofstream out = golden_output(1e-7, 1e-12);
  struct Case
  {
    const char *name;
    double      chi, mu_s, b;
  };
  for (const Case c : {Case{"Case I", 2.0, 3.144e-9, 0.},
                       Case{"Case II, b = 0.5", 0.5, 3.144e-9, 0.5},
                       Case{"uncoated", 0., 0., 0.}})
    {
      PhysicalParameters phys;
      phys.chi   = c.chi;
      phys.mu_s  = c.mu_s;
      phys.mu_sh = c.mu_s;
      phys.k_b   = 0.;
      const Scales        sc(phys);
      shell::MooneyRivlin law;
      law.softness_b = c.b;
      auto mat       = shell::material_from_scales(sc, {law});
      if (c.mu_s == 0.)
        mat.inv_Re_s = mat.inv_Re_sh = 0.;
      const double                   P_G0 = sc.P_st + 2. / sc.We;
      const reduced::SphericalBubble bubble(mat, sc.Re, sc.gamma, P_G0);

      const double omega0_formula =
        std::sqrt(3. * sc.gamma * P_G0 - 2. / sc.We + 4. * mat.G);
      const double    beta_formula = 2. / sc.Re + 2. * mat.inv_Re_s;
      const DampedFit fit          = fit_step_response(bubble, sc.P_st, 1e-5);
      const double    omega0 =
        std::sqrt(fit.omega_d * fit.omega_d + fit.beta * fit.beta);
      const double e_omega = std::abs(omega0 / omega0_formula - 1.);
      const double e_beta  = std::abs(fit.beta / beta_formula - 1.);
      out << c.name << ": f0 = " << omega0_formula * phys.frequency_MHz
          << " MHz, beta/omega0 = " << beta_formula / omega0_formula
          << "; step response agrees: omega0 within 1e-4 " << (e_omega < 1e-4)
          << ", beta within 1e-3 " << (e_beta < 1e-3) << std::endl;
      out << c.name << ": fitted omega0 = " << omega0 << ", beta = " << fit.beta
          << "; omega0/formula - 1 = " << e_omega
          << ", beta/formula - 1 = " << e_beta << std::endl;
      std::cout << c.name << ": omega0 " << omega0 << " formula "
                << omega0_formula << " (" << e_omega << "), beta " << fit.beta
                << " formula " << beta_formula << " (" << e_beta << ")"
                << std::endl;
      // The breathing mode of the linearisation against the formula.
      const std::complex<double> lambda_formula(
        -beta_formula,
        std::sqrt(omega0_formula * omega0_formula -
                  beta_formula * beta_formula));
      const double e_mode =
        std::abs(bubble.breathing_mode(sc.P_st) - lambda_formula) /
        std::abs(lambda_formula);
      out << c.name << ": breathing_mode() as the formula within 1e-6: "
          << (e_mode < 1e-6) << std::endl;
      MBSHELL_CHECK(e_mode < 1e-6, "breathing mode off by " << e_mode);
      MBSHELL_CHECK(e_omega < 1e-4, "omega0 off by " << e_omega);
      MBSHELL_CHECK(e_beta < 1e-3, "beta off by " << e_beta);
    }
}
