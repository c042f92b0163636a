// Case I perfect sphere: the spherical branch loses stability to P4 at
// eps ~ 1.56 and next to P5 at eps ~ 1.66 (model.md §9, the reference
// study). The spherical branch is the reduced radial model with the
// discrete stability operator (statics::SphericalBranch). The located eps
// against the number of B-spline elements, the observed order from successive
// differences, and the converged values within 0.5 % of the reference study's.

#include <deal.II/base/convergence_table.h>

#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/spherical_branch.h>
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
  // Critical points to 1e-7 relative (located to 1e-9), their differences
  // to 1e-8 absolute.
  std::ofstream                      out = golden_output(1e-7, 1e-8);
  const PhysicalParameters           phys;
  const Scales                       sc(phys);
  ConvergenceTable                   table;
  std::vector<std::array<double, 2>> eps;
  for (const unsigned int N : {16u, 32u, 64u})
    {
      const shell::BSplineCurve     curve(N);
      const statics::StaticScene    scene(curve,
                                       sc,
                                       {shell::MooneyRivlin()},
                                       shell::ReferenceShapeParameters());
      statics::ContinuationSettings s;
      s.initial_step       = 0.05;
      s.max_step           = 0.05;
      s.location_tolerance = 1e-9;
      const statics::Continuation    cont(scene.problem, s);
      const statics::SphericalBranch sphere(cont,
                                            scene.problem,
                                            scene.shape.q,
                                            s);
      statics::BranchLimits          limits;
      limits.eps_max          = 1.75;
      const statics::Branch b = sphere.follow(limits);
      MBSHELL_CHECK(b.critical.size() >= 2, "two bifurcations expected");
      MBSHELL_CHECK(b.critical[0].mode == 4 && b.critical[1].mode == 5,
                    "modes " << b.critical[0].mode << " "
                             << b.critical[1].mode);
      eps.push_back({{b.critical[0].point.eps, b.critical[1].point.eps}});
      table.add_value("elements", N);
      table.add_value("eps_P4", eps.back()[0]);
      table.add_value("eps_P5", eps.back()[1]);
    }
  for (const std::string c : {"eps_P4", "eps_P5"})
    table.set_precision(c, 6);
  table.write_text(std::cout);
  table.write_text(out);
  // Successive differences measure the error; their log2 ratio is the
  // observed order.
  for (unsigned int i = 0; i + 1 < eps.size(); ++i)
    for (std::ostream *s : {static_cast<std::ostream *>(&std::cout),
                            static_cast<std::ostream *>(&out)})
      *s << "difference " << i << "->" << i + 1 << ": "
         << std::abs(eps[i][0] - eps[i + 1][0]) << " "
         << std::abs(eps[i][1] - eps[i + 1][1]) << std::endl;

  const unsigned int k = eps.size() - 1;
  double             order[2];
  for (unsigned int m = 0; m < 2; ++m)
    order[m] = std::log2(std::abs(eps[k - 2][m] - eps[k - 1][m]) /
                         std::abs(eps[k - 1][m] - eps[k][m]));
  std::cout << "observed orders " << order[0] << " " << order[1] << std::endl;
  out << "eps_P4 (64 elements) = " << eps[k][0]
      << "\neps_P5 (64 elements) = " << eps[k][1] << std::endl;
  out << std::setprecision(4) << "observed orders " << order[0] << " "
      << order[1] << std::endl;
  // Both located on the reduced spherical branch (statics::SphericalBranch),
  // whose eigenvalues converge at order 4.
  out << "orders >= 3: " << (order[0] >= 3 && order[1] >= 3) << std::endl;
  out << "within 0.5 % of 1.56 and 1.66: "
      << (std::abs(eps[k][0] / 1.56 - 1) < 5e-3 &&
          std::abs(eps[k][1] / 1.66 - 1) < 5e-3)
      << std::endl;
  MBSHELL_CHECK(order[0] >= 3 && order[1] >= 3, "order");
  MBSHELL_CHECK(std::abs(eps[k][0] / 1.56 - 1) < 5e-3 &&
                  std::abs(eps[k][1] / 1.66 - 1) < 5e-3,
                "converged values");
}
