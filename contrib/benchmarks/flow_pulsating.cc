// Flow benchmark (not a test): the pulsating sphere R = 1 + 0.3 sin t,
// Re = 10, R_inf = 5, over one period, for several meshes, step tolerances
// and both linear solvers: wall time against the velocity error (x-weighted
// L2 against the exact truncated solution at t = 2 pi), the number of steps,
// the cost per step and per Newton iteration against the number of unknowns,
// and where the time goes. Run by contrib/benchmarks/flow_benchmark.sh.

#include <deal.II/base/mpi.h>
#include <deal.II/base/table_handler.h>
#include <deal.II/base/timer.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/prescribed_flow.h>

#include "pulsating_run.h"

#include <iostream>
#include <sstream>

using namespace dealii;
using namespace mbshell;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  TableHandler                     table;
  std::ostringstream               breakdown;
  for (const flow::LinearSolverType solver_type :
       {flow::LinearSolverType::direct, flow::LinearSolverType::gmres})
    for (const unsigned int refinements : {0u, 1u, 2u, 3u})
      for (const double tolerance : {1e-3, 1e-4, 1e-5})
        {
          if (refinements == 3 && tolerance != 1e-5)
            continue;
          const flow::ExteriorMeshParameters mesh = pulsating_mesh(refinements);
          flow::FlowParameters               fp   = pulsating_flow(solver_type);
          time::StepControl                  sc;
          sc.tolerance = tolerance;
          sc.initial   = 1e-3;
          sc.maximum   = 0.5;
          TimerOutput        timer(MPI_COMM_WORLD,
                            breakdown,
                            TimerOutput::never,
                            TimerOutput::wall_times);
          const PulsatingRun pulsating(mesh, fp, sc, 0.3, 2. * M_PI, timer);
          const auto        &solver = pulsating.solver();
          const unsigned int steps = pulsating.steps, newton = pulsating.newton,
                             linear = pulsating.linear;
          const double seconds      = pulsating.seconds;
          const auto   e =
            flow::flow_errors(solver.navier_stokes(),
                              solver.solution(),
                              pulsating.exact(fp, mesh, solver.time()));
          table.add_value(
            "solver",
            selection_name(solver_type,
                           flow::FlowParameters::linear_solver_names));
          table.add_value("refinements", refinements);
          table.add_value("unknowns",
                          solver.navier_stokes().dof_handler().n_dofs());
          table.add_value("tolerance", tolerance);
          table.add_value("steps", steps);
          table.add_value("Newton its", newton);
          table.add_value("linear its", linear);
          table.add_value("u error", e.velocity_L2);
          table.add_value("p error", e.pressure_L2);
          table.add_value("wall s", seconds);
          table.add_value("ms per step", 1e3 * seconds / steps);
          table.add_value("ms per Newton it", 1e3 * seconds / newton);
          if (refinements == 3)
            {
              breakdown
                << "\n"
                << selection_name(solver_type,
                                  flow::FlowParameters::linear_solver_names)
                << ", 3 refinements, tolerance " << tolerance << ":\n";
              timer.print_summary();
            }
        }
  for (const std::string c : {"u error", "p error"})
    table.set_scientific(c, true);
  for (const std::string c : {"wall s", "ms per step", "ms per Newton it"})
    table.set_precision(c, 1);
  table.set_scientific("tolerance", true);
  table.set_precision("tolerance", 0);
  table.write_text(std::cout, TableHandler::org_mode_table);
  std::cout << breakdown.str() << std::endl;
}
