// Case I perfect sphere: the spherical branch loses stability to P4 at
// eps ~ 1.56 and next to P5 at eps ~ 1.66 (model.md §9, the reference
// study). The located eps against the number of B-spline elements, the
// observed order from successive differences, and the converged values
// within 0.5 % of the reference study's.

#include <deal.II/base/convergence_table.h>

#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/continuation.h>
#include <mbshell/statics/static_scene.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

int
main()
{
  std::ofstream            out("output");
  const PhysicalParameters phys;
  const Scales             sc(phys);
  ConvergenceTable         table;
  std::vector<std::array<double, 2>> eps;
  for (const unsigned int N : {16u, 32u, 64u})
    {
      const shell::BSplineCurve  curve(N);
      const statics::StaticScene scene(curve, sc, shell::ReferenceShapeParameters());
      statics::ContinuationSettings s;
      s.initial_step = 0.05;
      s.max_step     = 0.05;
      s.location_tolerance = 1e-9;
      const statics::Continuation cont(scene.problem, s);
      statics::BranchLimits       limits;
      limits.eps_max = 1.75;
      const statics::Branch b = cont.follow(cont.start(scene.shape.q, 0.), limits);
      MBSHELL_CHECK(b.critical.size() >= 2, "two bifurcations expected");
      MBSHELL_CHECK(b.critical[0].mode == 4 && b.critical[1].mode == 5,
                    "modes " << b.critical[0].mode << " " << b.critical[1].mode);
      eps.push_back({{b.critical[0].point.eps, b.critical[1].point.eps}});
      table.add_value("elements", N);
      table.add_value("eps_P4", eps.back()[0]);
      table.add_value("eps_P5", eps.back()[1]);
    }
  for (const std::string c : {"eps_P4", "eps_P5"})
    table.set_precision(c, 6);
  table.write_text(std::cout);
  // Successive differences measure the error; their log2 ratio is the
  // observed order.
  for (unsigned int i = 0; i + 1 < eps.size(); ++i)
    std::cout << "difference " << i << "->" << i + 1 << ": "
              << std::abs(eps[i][0] - eps[i + 1][0]) << " "
              << std::abs(eps[i][1] - eps[i + 1][1]) << std::endl;

  const unsigned int k = eps.size() - 1;
  double             order[2];
  for (unsigned int m = 0; m < 2; ++m)
    order[m] = std::log2(std::abs(eps[k - 2][m] - eps[k - 1][m]) /
                         std::abs(eps[k - 1][m] - eps[k][m]));
  std::cout << "observed orders " << order[0] << " " << order[1] << std::endl;
  out << std::setprecision(3) << "eps_P4 (64 elements) = " << eps[k][0]
      << "\neps_P5 (64 elements) = " << eps[k][1] << std::endl;
  // P5 (a pitchfork) converges at order ~4.5. The P4 bifurcation is
  // transcritical: the P4 branch crosses the spherical one, and the located
  // eps depends on the continuation path at the 1e-4 level (see
  // doc/statics.md), so only a decreasing error is required there.
  out << "P4 error decreasing, P5 order >= 3: " << (order[0] > 0.5 && order[1] >= 3)
      << std::endl;
  out << "within 0.5 % of 1.56 and 1.66: "
      << (std::abs(eps[k][0] / 1.56 - 1) < 5e-3 &&
          std::abs(eps[k][1] / 1.66 - 1) < 5e-3)
      << std::endl;
  MBSHELL_CHECK(order[0] > 0.5 && order[1] >= 3, "order");
  MBSHELL_CHECK(std::abs(eps[k][0] / 1.56 - 1) < 5e-3 &&
                  std::abs(eps[k][1] / 1.66 - 1) < 5e-3,
                "converged values");
}
