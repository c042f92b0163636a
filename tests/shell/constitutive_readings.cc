// The readings of the shell law that doc/readings.md measures, each against
// a closed form:
// * the Hookean membrane's tensions are the derivatives of its energy,
//   tau_s = (1/lp) dW/dls (central differences), and the law has the same
//   small-strain area modulus as Mooney-Rivlin and the shear modulus
//   chi (1 - nu_m)/(1 + nu_m) (chi/3 at nu_m = 0.5, as Mooney-Rivlin);
// * the bending energy per reference or per current area of a uniformly
//   scaled sphere (radius lambda, reference radius 1) with the strain
//   k - k0 = 1/lambda - 1 in both directions:
//   E_b = 4 pi (K_B/2) 2 (1 + nu) (1/lambda - 1)^2, times lambda^2 per
//   current area; the strain lambda k - k0 vanishes there in both readings.

#include <mbshell/shell/reference_shape.h>
#include <mbshell/shell/shell_model.h>

#include <cmath>
#include <fstream>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  // Tension error of a law against central differences of its energy.
  double
  tension_fd_error(const shell::ShellMaterial &m)
  {
    double err = 0.;
    for (const double ls : {0.8, 0.97, 1.0, 1.1})
      for (const double lp : {0.85, 1.0, 1.05})
        {
          double       tau_s, tau_p;
          const double h = 1e-6;
          shell::membrane_tensions(m, ls, lp, tau_s, tau_p);
          const double dWs = (shell::membrane_energy(m, ls + h, lp) -
                              shell::membrane_energy(m, ls - h, lp)) /
                             (2. * h);
          const double dWp = (shell::membrane_energy(m, ls, lp + h) -
                              shell::membrane_energy(m, ls, lp - h)) /
                             (2. * h);
          err = std::max({err,
                          std::abs(tau_s - dWs / lp) / m.G,
                          std::abs(tau_p - dWp / ls) / m.G});
        }
    return err;
  }

  // Small-strain moduli of a law: W = (K/2)(e_s + e_p)^2 + (mu/2)(e_s -
  // e_p)^2 + O(e^3), read off from an equibiaxial and a pure-shear strain.
  void
  small_strain_moduli(const shell::ShellMaterial &m, double &K, double &mu)
  {
    const double e = 1e-4;
    K              = shell::membrane_energy(m, 1. + e, 1. + e) / (2. * e * e);
    mu             = shell::membrane_energy(m, 1. + e, 1. - e) / (2. * e * e);
  }
} // namespace

int
main()
{
  std::ofstream out = golden_output(1e-6, 1e-9);

  shell::ShellMaterial mr;
  mr.G  = 2.5;
  mr.nu = 0.8;
  shell::ShellMaterial hookean(mr);
  hookean.hookean_membrane = true;
  for (const double nu_m : {0.5, 0.8})
    {
      hookean.membrane_nu = nu_m;
      const double err    = tension_fd_error(hookean);
      double       K, mu;
      small_strain_moduli(hookean, K, mu);
      out << "Hookean nu_m = " << nu_m << ": tension error " << (err < 1e-8)
          << ", K/chi = " << K / hookean.G << ", mu/chi = " << mu / hookean.G
          << " (closed form " << (1. - nu_m) / (1. + nu_m) << ")" << std::endl;
      MBSHELL_CHECK(err < 1e-8, "Hookean tensions off by " << err);
      MBSHELL_CHECK(std::abs(K / hookean.G - 1.) < 1e-3 &&
                      std::abs(mu / hookean.G - (1. - nu_m) / (1. + nu_m)) <
                        1e-3,
                    "moduli " << K << " " << mu);
    }
  {
    double K, mu;
    small_strain_moduli(mr, K, mu);
    out << "Mooney-Rivlin: tension error " << (tension_fd_error(mr) < 1e-8)
        << ", K/chi = " << K / mr.G << ", mu/chi = " << mu / mr.G << std::endl;
    MBSHELL_CHECK(std::abs(mu / mr.G - 1. / 3.) < 1e-3, "MR shear " << mu);
  }

  // Bending alone: no membrane, no surface tension.
  shell::ShellMaterial bend;
  bend.G   = 0.;
  bend.K_B = 0.3;
  bend.nu  = 0.8;
  const shell::BSplineCurve   curve(64);
  const shell::ReferenceShape sphere =
    shell::make_reference_shape(curve, shell::ReferenceShapeParameters());
  const double   lambda = 0.9;
  Vector<double> q_ref(sphere.q);
  q_ref /= sphere.R_sph;
  Vector<double> q(q_ref);
  q *= lambda;
  const double strain = 1. / lambda - 1.;
  const double E_ref =
    4. * M_PI * 0.5 * bend.K_B * 2. * (1. + bend.nu) * strain * strain;
  for (const bool current : {false, true})
    for (const bool stretched : {false, true})
      {
        shell::ShellMaterial m(bend);
        m.bending_per_current_area = current;
        m.stretched_curvature      = stretched;
        const shell::ShellModel model(curve, m, q_ref);
        const double            E = model.internal_energy(q);
        const double            expected =
          stretched ? 0. : E_ref * (current ? lambda * lambda : 1.);
        const double err = std::abs(E - expected) / E_ref;
        out << "bending per " << (current ? "current" : "reference")
            << " area, strain " << (stretched ? "lambda k - k0" : "k - k0")
            << ": E_b = " << E << ", closed form " << expected << std::endl;
        MBSHELL_CHECK(err < 1e-6, "bending energy off by " << err);
      }
}
