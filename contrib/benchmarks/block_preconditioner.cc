// Block preconditioner benchmark (not a test): GMRES iterations per Newton
// iteration of the block-triangular preconditioner (doc/flow.md) against
// the mesh, and wall time against the direct solver. The pulsating sphere
// R = 1 + a sin t (a = 0.1, Re = 10, R_inf = 5, 8 interface faces, plain
// traction), fixed steps dt = 0.05 to t = 0.2, refinements 0 to 3. Run by
// contrib/benchmarks/block_preconditioner.sh (also under mpirun).

#include <deal.II/base/mpi.h>
#include <deal.II/base/table_handler.h>
#include <deal.II/base/timer.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/prescribed_flow.h>

#include "pulsating_run.h"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace dealii;
using namespace mbshell;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int max_refinements = argc > 1 ? std::atoi(argv[1]) : 3;
  TableHandler       table;
  std::ostringstream breakdown;
  for (const auto &[solver_type, direct_solver] :
       std::vector<std::pair<flow::LinearSolverType, std::string>>{
         {flow::LinearSolverType::block, "Amesos_Klu"},
         {flow::LinearSolverType::direct, "Amesos_Klu"},
         {flow::LinearSolverType::direct, "Amesos_Mumps"}})
    for (unsigned int refinements = 0; refinements <= max_refinements;
         ++refinements)
      {
        if (argc > 2 &&
            argv[2] !=
              selection_name(solver_type,
                             flow::FlowParameters::linear_solver_names))
          continue;
        const flow::ExteriorMeshParameters mesh = pulsating_mesh(refinements);
        flow::FlowParameters               fp   = pulsating_flow(solver_type);
        fp.direct_solver                        = direct_solver;
        time::StepControl sc;
        sc.adaptive = false;
        sc.initial  = 0.05;
        sc.maximum  = 0.05;
        TimerOutput        timer(MPI_COMM_WORLD,
                          breakdown,
                          TimerOutput::never,
                          TimerOutput::wall_times);
        const PulsatingRun pulsating(mesh, fp, sc, 0.1, 0.2, timer);
        const auto        &solver = pulsating.solver();
        if (refinements == max_refinements)
          {
            breakdown << "\n"
                      << (solver_type == flow::LinearSolverType::direct ?
                            direct_solver :
                            std::string("block"))
                      << ", " << refinements << " refinements:\n";
            timer.print_summary();
          }
        const double pressure =
          flow::mean_interface_pressure(solver.navier_stokes(),
                                        solver.solution());
        table.add_value(
          "solver",
          selection_name(solver_type,
                         flow::FlowParameters::linear_solver_names));
        table.add_value("factorisation",
                        solver_type == flow::LinearSolverType::direct ?
                          direct_solver.substr(7) :
                          std::string("-"));
        table.add_value("refinements", refinements);
        table.add_value("unknowns",
                        solver.navier_stokes().dof_handler().n_dofs());
        table.add_value("steps", pulsating.steps);
        table.add_value("Newton its", pulsating.newton);
        table.add_value("linear its", pulsating.linear);
        table.add_value("its per Newton",
                        double(pulsating.linear) / pulsating.newton);
        table.add_value("interface p", pressure);
        table.add_value("wall s", pulsating.seconds);
      }
  table.set_precision("its per Newton", 1);
  table.set_precision("interface p", 10);
  table.set_precision("wall s", 2);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      table.write_text(std::cout, TableHandler::org_mode_table);
      std::cout << breakdown.str() << std::endl;
    }
}
