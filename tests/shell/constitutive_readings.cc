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
//   The reduced spherical model's bending pressure dW_b/dR / R^2 (its own
//   evaluation of the law on the sphere) equals dE_b/dlambda / (4 pi
//   lambda^2) of the B-spline shell by central differences, and the
//   closed form's derivative.

#include <mbshell/reduced/spherical_bubble.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/shell/shell_model.h>

#include <cmath>
#include <fstream>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  double
  W(const shell::ShellMaterial &m, const double ls, const double lp)
  {
    return shell::membrane_energy(m.membrane, m.G, ls, lp);
  }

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
          shell::membrane_tensions(m.membrane, m.G, ls, lp, tau_s, tau_p);
          const double dWs = (W(m, ls + h, lp) - W(m, ls - h, lp)) / (2. * h);
          const double dWp = (W(m, ls, lp + h) - W(m, ls, lp - h)) / (2. * h);
          err              = std::max({err,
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
    K              = W(m, 1. + e, 1. + e) / (2. * e * e);
    mu             = W(m, 1. + e, 1. - e) / (2. * e * e);
  }
} // namespace

int
main()
{
  std::ofstream out = golden_output(1e-6, 1e-9);

  shell::ShellMaterial mr;
  mr.G = 2.5;
  shell::ShellMaterial hookean(mr);
  for (const double nu_m : {0.5, 0.8})
    {
      shell::Hookean law;
      law.nu_m         = nu_m;
      hookean.membrane = law;
      const double err = tension_fd_error(hookean);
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

  // Skalak: the tensions against the energy, the small-strain moduli (area
  // chi, shear chi/(1+2C)) and the equibiaxial tension in closed form,
  // tau = G_s [lambda^2 - 1 + C lambda^2 (lambda^4 - 1)] with
  // G_s = chi/(1+2C) (from dW/dlambda_s of W = (G_s/4)(I1^2 + 2 I1 - 2 I2
  // + C I2^2) by hand), which grows as lambda^6 where Mooney-Rivlin's
  // (G/3)(1 - lambda^-6) saturates.
  for (const double C : {1., 10.})
    {
      shell::Skalak law;
      law.C = C;
      shell::ShellMaterial skalak(mr);
      skalak.membrane  = law;
      const double err = tension_fd_error(skalak);
      double       K, mu;
      small_strain_moduli(skalak, K, mu);
      double tension_err = 0.;
      for (const double lambda : {0.9, 1.05, 1.3, 1.6})
        {
          double       tau_s, tau_p;
          const double Gs = skalak.G / (1. + 2. * C);
          shell::membrane_tensions(
            skalak.membrane, skalak.G, lambda, lambda, tau_s, tau_p);
          const double closed =
            Gs * (lambda * lambda - 1. +
                  C * lambda * lambda * (std::pow(lambda, 4) - 1.));
          tension_err = std::max({tension_err,
                                  std::abs(tau_s - closed) / std::abs(closed),
                                  std::abs(tau_p - closed) / std::abs(closed)});
        }
      out << "Skalak C = " << C << ": tension error " << (err < 1e-8)
          << ", K/chi = " << K / skalak.G << ", mu/chi = " << mu / skalak.G
          << " (closed form " << 1. / (1. + 2. * C)
          << "), equibiaxial tension as closed form " << (tension_err < 1e-12)
          << std::endl;
      MBSHELL_CHECK(err < 1e-8, "Skalak tensions off by " << err);
      MBSHELL_CHECK(std::abs(K / skalak.G - 1.) < 1e-3 &&
                      std::abs(mu / skalak.G - 1. / (1. + 2. * C)) < 1e-3,
                    "Skalak moduli " << K << " " << mu);
      MBSHELL_CHECK(tension_err < 1e-12,
                    "Skalak equibiaxial tension off by " << tension_err);
    }

  // Bending alone: no membrane, no surface tension.
  shell::ShellMaterial bend;
  bend.G          = 0.;
  bend.K_B        = 0.3;
  const double nu = std::get<shell::QuadraticBending>(bend.bending).nu;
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
    4. * M_PI * 0.5 * bend.K_B * 2. * (1. + nu) * strain * strain;
  // dE_ref/dlambda, with d(strain)/dlambda = -1/lambda^2.
  const double dE_ref =
    4. * M_PI * bend.K_B * 2. * (1. + nu) * strain * (-1. / (lambda * lambda));
  for (const bool current : {false, true})
    for (const bool stretched : {false, true})
      {
        shell::QuadraticBending law;
        law.bending_per_current_area = current;
        law.stretched_curvature      = stretched;
        shell::ShellMaterial m(bend);
        m.bending = law;
        const shell::ShellModel model(curve, m, q_ref);
        const double            E = model.internal_energy(q);
        const double            expected =
          stretched ? 0. : E_ref * (current ? lambda * lambda : 1.);
        const double err = std::abs(E - expected) / E_ref;
        out << "bending per " << (current ? "current" : "reference")
            << " area, strain " << (stretched ? "lambda k - k0" : "k - k0")
            << ": E_b = " << E << ", closed form " << expected << std::endl;
        MBSHELL_CHECK(err < 1e-6, "bending energy off by " << err);

        // The reduced model against the shell's energy along the dilation.
        const double   h = 1e-5;
        Vector<double> qp(q_ref), qm(q_ref);
        qp *= lambda + h;
        qm *= lambda - h;
        const double dE =
          (model.internal_energy(qp) - model.internal_energy(qm)) / (2. * h);
        const double dE_expected =
          stretched ?
            0. :
            (current ? dE_ref * lambda * lambda + E_ref * 2. * lambda : dE_ref);
        const double p_shell = dE / (4. * M_PI * lambda * lambda);
        const double p_reduced =
          reduced::SphericalBubble(m, 1., 1., 1.).bending_pressure(lambda);
        const double p_scale = std::abs(dE_ref) / (4. * M_PI * lambda * lambda);
        const double err_reduced = std::abs(p_reduced - p_shell) / p_scale;
        const double err_closed =
          std::abs(dE_expected / (4. * M_PI * lambda * lambda) - p_shell) /
          p_scale;
        out << "  reduced model's bending pressure " << p_reduced
            << ", the shell's " << p_shell << ": within 1e-6 "
            << (err_reduced < 1e-6) << ", closed form within 1e-6 "
            << (err_closed < 1e-6) << std::endl;
        MBSHELL_CHECK(err_reduced < 1e-6 && err_closed < 1e-6,
                      "bending pressure off by " << err_reduced
                                                 << " (reduced), " << err_closed
                                                 << " (closed form)");
      }
}
