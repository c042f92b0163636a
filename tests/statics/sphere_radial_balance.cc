// A compressed perfect sphere against the scalar radial balance
//   P_G(R) - P_inf = 2/(We R) + 2 tau(R)/R,
// tau the Mooney-Rivlin tension at the uniform stretch lambda = R and R the
// equivalent radius of the computed shape, over eps in [0, 1.5]. The discrete
// reference sphere is only O(h^4) round; the uniformly scaled discrete shape
// is nevertheless an exact discrete equilibrium up to that O(h^4), so the
// relative error is printed against the resolution and the finest must be
// below 1e-9.

#include <deal.II/base/convergence_table.h>

#include <mbshell/reduced/spherical_bubble.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/static_scene.h>

#include <cmath>
#include <fstream>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

int
main()
{
  // The balance holds to round-off (1e-12 and below): compared to 1e-10
  // absolute, ten times below the assertion.
  std::ofstream            out = golden_output(1e-6, 1e-10);
  const PhysicalParameters phys;
  const Scales             sc(phys);
  const auto mat = shell::material_from_scales(sc, {shell::MooneyRivlin()});
  ConvergenceTable table;
  double           finest = 0.;
  for (const unsigned int N : {16u, 32u, 64u})
    {
      const shell::BSplineCurve  curve(N);
      const statics::StaticScene scene(curve,
                                       sc,
                                       {shell::MooneyRivlin()},
                                       shell::ReferenceShapeParameters());
      const auto                &model   = scene.model;
      const auto                &problem = scene.problem;
      Vector<double>             q(scene.shape.q);
      double                     max_err = 0.;
      for (double eps = 0.; eps <= 1.5 + 1e-12; eps += 0.25)
        {
          MBSHELL_CHECK(problem.solve(q, eps, statics::NewtonSettings()) > 0,
                        "Newton failed at eps = " << eps);
          const double V = model.volume(q);
          const double R = std::cbrt(3. * V / (4. * M_PI));
          double       tau_s, tau_p;
          shell::membrane_tensions(mat.membrane, mat.G, R, R, tau_s, tau_p);
          const double lhs =
            problem.gas_pressure(V) - problem.far_field_pressure(eps);
          const double rhs = 2. * mat.inv_We / R + 2. * tau_s / R;
          max_err = std::max(max_err, std::abs(lhs - rhs) / std::abs(rhs));
        }
      table.add_value("elements", N);
      table.add_value("max rel error", max_err);
      out << N << " elements: max relative error " << max_err << std::endl;
      finest = max_err;
    }
  table.set_scientific("max rel error", true);
  table.set_precision("max rel error", 2);
  table.evaluate_convergence_rates("max rel error",
                                   "elements",
                                   ConvergenceTable::reduction_rate_log2,
                                   1);
  table.write_text(std::cout);
  out << "finest resolution: relative error below 1e-9: " << (finest < 1e-9)
      << std::endl;
  MBSHELL_CHECK(finest < 1e-9, "relative error " << finest);

  // The bending strain k - k0 bends the dilated sphere: the reduced model's
  // wall pressure (membrane, surface tension and the law's bending pressure)
  // balances the shell's equilibrium, and the bending share is far above
  // the error, so a wrong sign or a missing term fails. The discrete sphere
  // is round to O(h^4) only, and its curvature change shows it: 1.2e-9.
  shell::QuadraticBending curvature_change;
  curvature_change.stretched_curvature = false;
  const shell::BSplineCurve      curve(64);
  const statics::StaticScene     scene(curve,
                                   sc,
                                   {shell::MooneyRivlin(), curvature_change},
                                   shell::ReferenceShapeParameters());
  const reduced::SphericalBubble bubble(scene.material, sc.Re, sc.gamma, 1.);
  Vector<double>                 q(scene.shape.q);
  double                         max_err = 0., max_share = 0.;
  for (double eps = 0.; eps <= 1.5 + 1e-12; eps += 0.25)
    {
      MBSHELL_CHECK(scene.problem.solve(q, eps, statics::NewtonSettings()) > 0,
                    "Newton failed at eps = " << eps << " with k - k0");
      const double V = scene.model.volume(q);
      const double R = std::cbrt(3. * V / (4. * M_PI));
      const double lhs =
        scene.problem.gas_pressure(V) - scene.problem.far_field_pressure(eps);
      const double rhs = bubble.gas_pressure(R) - bubble.wall_pressure(R, 0.);
      max_err          = std::max(max_err, std::abs(lhs - rhs) / std::abs(rhs));
      max_share =
        std::max(max_share, std::abs(bubble.bending_pressure(R) / rhs));
    }
  out << "k - k0, 64 elements: reduced wall pressure within 1e-8: "
      << (max_err < 1e-8) << ", bending share above 1e3 times the error: "
      << (max_share > 1e3 * max_err) << std::endl;
  std::cout << "k - k0: error " << max_err << ", bending share " << max_share
            << std::endl;
  MBSHELL_CHECK(max_err < 1e-8 && max_share > 1e3 * max_err,
                "k - k0: error " << max_err << ", bending share " << max_share);
}
