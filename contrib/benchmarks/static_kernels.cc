// Cost of the static solver's building blocks against the number of B-spline
// elements (Case I, north dimple): one residual + exact Jacobian (Sacado),
// one stability eigenproblem (LAPACK), one Newton solve from the reference
// shape to eps = 0.5. Not a test; run by
// contrib/benchmarks/static_benchmark.sh.

#include <deal.II/base/table_handler.h>
#include <deal.II/base/timer.h>

#include <mbshell/statics/static_scene.h>

#include <iostream>

using namespace dealii;
using namespace mbshell;

int
main()
{
  const PhysicalParameters phys;
  const Scales             scales(phys);
  TableHandler             table;
  for (const unsigned int N : {16u, 24u, 32u, 48u, 64u, 128u})
    {
      const shell::BSplineCurve       curve(N);
      shell::ReferenceShapeParameters shape;
      shape.location = shell::ReferenceShapeParameters::Location::north;
      const statics::StaticScene scene(curve,
                                       scales,
                                       {shell::MooneyRivlin()},
                                       shape);
      const auto                &problem = scene.problem;
      Vector<double>             R;
      FullMatrix<double>         J;
      // Repeat each kernel until it has run for at least 0.2 s.
      auto time_of = [](const auto &kernel) {
        Timer        timer;
        unsigned int n = 0;
        do
          {
            kernel();
            ++n;
          }
        while (timer.wall_time() < 0.2);
        return timer.wall_time() / n;
      };
      const double t_residual =
        time_of([&] { problem.residual(scene.shape.q, 0.5, R, &J, nullptr); });
      const double t_stability = time_of([&] { problem.stability(J, false); });
      int          its         = 0;
      const double t_solve     = time_of([&] {
        Vector<double> q(scene.shape.q);
        its = problem.solve(q, 0.5, statics::NewtonSettings());
      });
      table.add_value("elements", N);
      table.add_value("dofs", problem.n_dofs());
      table.add_value("residual+Jacobian ms", 1e3 * t_residual);
      table.add_value("stability ms", 1e3 * t_stability);
      table.add_value("Newton its", its);
      table.add_value("Newton solve ms", 1e3 * t_solve);
    }
  for (const std::string c :
       {"residual+Jacobian ms", "stability ms", "Newton solve ms"})
    table.set_precision(c, 3);
  table.write_text(std::cout, TableHandler::org_mode_table);
}
