// Linear stability of the stress-free perfect sphere (eps = 0): the
// generalized eigenvalues J v = mu M v (M the L^2 Gram matrix) of the
// discrete shell against the independent linearised calculation of
// doc/theory/linear-stability.md. For a Legendre mode n (L = n(n+1)) with
// normal displacement W P_n and tangential V dP_n/dtheta,
//   K = [[4G + B + (L-2)/We, -2GL - B], [-2GL - B, G L^2 + S L(L-2) + B]],
//   M = diag(1, L),  B = K_B L (L - 1 + nu),
// with G the area modulus and S the membrane's small-strain shear modulus
// (G/3 for Mooney-Rivlin, G (1-nu_m)/(1+nu_m) for the Hookean law), and mu
// are the roots of det(K - mu M) = 0. The lower root (the bending branch
// that buckles) and the upper root (membrane branch) are compared for
// n = 2..6 at several resolutions, for Mooney-Rivlin and for the Hookean
// membrane with nu_m = 0.8; the error must converge.

#include <deal.II/base/convergence_table.h>

#include <mbshell/shell/reference_shape.h>
#include <mbshell/shell/shape_modes.h>
#include <mbshell/statics/static_scene.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

// S: the membrane's small-strain shear modulus.
void
analytic(const shell::ShellMaterial &m,
         const double                S,
         const unsigned int          n,
         double                      mu[2])
{
  const double L = n * (n + 1.);
  const double B =
    m.K_B * L * (L - 1. + std::get<shell::QuadraticBending>(m.bending).nu);
  const double K11 = 4. * m.G + B + (L - 2.) * m.inv_We;
  const double K12 = -2. * m.G * L - B;
  const double K22 = m.G * L * L + S * L * (L - 2.) + B;
  const double b   = K11 * L + K22;
  const double c   = K11 * K22 - K12 * K12;
  const double d   = std::sqrt(b * b - 4. * L * c);
  mu[0]            = (b - d) / (2. * L);
  mu[1]            = (b + d) / (2. * L);
}

void
check_material(const PhysicalParameters &phys,
               const shell::MembraneLaw &law,
               const double              shear_over_chi,
               std::ofstream            &out)
{
  const Scales        sc(phys);
  const auto          mat = shell::material_from_scales(sc, {law});
  ConvergenceTable    table;
  std::vector<double> finest_error(2, 0.);
  for (const unsigned int N : {16u, 32u, 64u})
    {
      const shell::BSplineCurve  curve(N);
      const statics::StaticScene scene(curve,
                                       sc,
                                       {law},
                                       shell::ReferenceShapeParameters());
      const auto                &model   = scene.model;
      const auto                &problem = scene.problem;
      Vector<double>             q(scene.shape.q);
      MBSHELL_CHECK(problem.solve(q, 0., statics::NewtonSettings()) > 0,
                    "Newton failed");
      Vector<double>     R;
      FullMatrix<double> J;
      problem.residual(q, 0., R, &J, nullptr);
      const statics::Stability s = problem.stability(J, true, true);
      table.add_value("elements", N);
      std::vector<double> err(2, 0.);
      for (unsigned int n = 2; n <= 6; ++n)
        {
          double mu[2];
          analytic(mat, shear_over_chi * mat.G, n, mu);
          // FE eigenvalues whose eigenvector's normal part is mode n, the
          // two lowest of them.
          std::vector<double> found;
          for (unsigned int k = 0; k < s.eigenvalues.size() && found.size() < 2;
               ++k)
            if (shell::dominant_mode(shell::normal_displacement_modes(
                  model, q, s.eigenvectors[k], 12)) == n)
              found.push_back(s.eigenvalues[k]);
          MBSHELL_CHECK(found.size() == 2, "mode " << n << " not found");
          for (unsigned int b = 0; b < 2; ++b)
            err[b] = std::max(err[b], std::abs(found[b] - mu[b]) / mu[b]);
          if (N == 64)
            out << "n = " << n << ": mu_bending = " << std::setprecision(5)
                << mu[0] << ", mu_membrane = " << mu[1] << std::endl;
        }
      table.add_value("bending err", err[0]);
      table.add_value("membrane err", err[1]);
      finest_error = err;
    }
  for (const std::string c : {"bending err", "membrane err"})
    {
      table.set_scientific(c, true);
      table.set_precision(c, 6);
      table.evaluate_convergence_rates(c,
                                       "elements",
                                       ConvergenceTable::reduction_rate_log2,
                                       1);
    }
  table.write_text(std::cout);
  table.write_text(out);
  out << "relative errors at 64 elements below 1e-4: "
      << (finest_error[0] < 1e-4 && finest_error[1] < 1e-4) << std::endl;
  MBSHELL_CHECK(finest_error[0] < 1e-4 && finest_error[1] < 1e-4,
                "eigenvalue mismatch " << finest_error[0] << " "
                                       << finest_error[1]);
}

int
main()
{
  // Eigenvalue errors to 1e-4 relative (an eigenvalue drift of 1e-8).
  std::ofstream      out = golden_output(1e-4, 1e-12);
  PhysicalParameters phys;
  out << "Mooney-Rivlin membrane" << std::endl;
  check_material(phys, shell::MooneyRivlin(), 1. / 3., out);
  shell::Hookean hookean;
  hookean.nu_m = 0.8;
  out << "Hookean membrane, nu_m = 0.8" << std::endl;
  check_material(phys, hookean, (1. - 0.8) / (1. + 0.8), out);
  shell::Skalak skalak;
  skalak.C = 2.;
  out << "Skalak membrane, C = 2" << std::endl;
  check_material(phys, skalak, 1. / (1. + 2. * 2.), out);
}
