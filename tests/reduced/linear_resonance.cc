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
#include <fstream>
#include <iomanip>
#include <vector>

#include "../tests.h"

using namespace mbshell;

namespace
{
  struct Fit
  {
    double omega_d, beta;
  };

  Fit
  fit_step_response(const reduced::SphericalBubble &bubble,
                    const double                    P_st,
                    const double                    eps)
  {
    Forcing forcing;
    forcing.type      = "step";
    forcing.amplitude = eps;
    reduced::RadialIntegrator integ(bubble,
                                    forcing,
                                    P_st,
                                    reduced::RadialState());
    const double R_eq = bubble.equilibrium_radius(P_st * (1. + eps));
    // Samples of x = R - R_eq over a few damped periods.
    const double        h = 1e-3;
    std::vector<double> x;
    for (double t = 0.; t < 30.; t += h)
      {
        integ.advance_to(t);
        x.push_back(integ.state().R - R_eq);
      }
    std::vector<double> crossings, extrema;
    for (unsigned int i = 1; i + 1 < x.size(); ++i)
      {
        if (x[i] * x[i + 1] < 0.)
          crossings.push_back(h * (i + x[i] / (x[i] - x[i + 1])));
        if ((x[i] - x[i - 1]) * (x[i + 1] - x[i]) < 0.)
          {
            // Parabola through three samples.
            const double a = 0.5 * (x[i + 1] - 2. * x[i] + x[i - 1]);
            const double b = 0.5 * (x[i + 1] - x[i - 1]);
            extrema.push_back(std::abs(x[i] - b * b / (4. * a)));
          }
      }
    MBSHELL_CHECK(crossings.size() >= 6 && extrema.size() >= 6,
                  "too few oscillations: " << crossings.size());
    const unsigned int n = std::min(crossings.size(), extrema.size()) - 1;
    const double       half_period =
      (crossings[n] - crossings[1]) / static_cast<double>(n - 1);
    const double omega_d = M_PI / half_period;
    const double beta =
      std::log(extrema[1] / extrema[n]) / ((n - 1) * half_period);
    return {omega_d, beta};
  }
} // namespace

int
main()
{
  std::ofstream out("output");
  out << std::setprecision(4);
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
      phys.chi        = c.chi;
      phys.mu_s       = c.mu_s;
      phys.mu_sh      = c.mu_s;
      phys.softness_b = c.b;
      phys.k_b        = 0.;
      const Scales sc(phys);
      auto         mat = shell::material_from_scales(sc);
      if (c.mu_s == 0.)
        mat.inv_Re_s = mat.inv_Re_sh = 0.;
      const double                   P_G0 = sc.P_st + 2. / sc.We;
      const reduced::SphericalBubble bubble(mat, sc.Re, sc.gamma, P_G0);

      const double omega0_formula =
        std::sqrt(3. * sc.gamma * P_G0 - 2. / sc.We + 4. * mat.G);
      const double beta_formula = 2. / sc.Re + 2. * mat.inv_Re_s;
      const Fit    fit          = fit_step_response(bubble, sc.P_st, 1e-5);
      const double omega0 =
        std::sqrt(fit.omega_d * fit.omega_d + fit.beta * fit.beta);
      const double e_omega = std::abs(omega0 / omega0_formula - 1.);
      const double e_beta  = std::abs(fit.beta / beta_formula - 1.);
      out << c.name << ": f0 = " << omega0_formula * phys.frequency_MHz
          << " MHz, beta/omega0 = " << beta_formula / omega0_formula
          << "; step response agrees: omega0 within 1e-4 " << (e_omega < 1e-4)
          << ", beta within 1e-3 " << (e_beta < 1e-3) << std::endl;
      std::cout << c.name << ": omega0 " << omega0 << " formula "
                << omega0_formula << " (" << e_omega << "), beta " << fit.beta
                << " formula " << beta_formula << " (" << e_beta << ")"
                << std::endl;
      MBSHELL_CHECK(e_omega < 1e-4, "omega0 off by " << e_omega);
      MBSHELL_CHECK(e_beta < 1e-3, "beta off by " << e_beta);
    }
}
