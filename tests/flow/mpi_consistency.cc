// MPI: the pulsating sphere (a = 0.3, adaptive BDF2) on all ranks against
// the same run on rank 0 alone (MPI_COMM_SELF): the same steps and the same
// interface pressure, volume and velocity error to solver tolerance. Also
// the GMRES solver (lagged factorisation as preconditioner) against the
// direct one on all ranks, and GMRES with the block preconditioner.

#include <deal.II/base/mpi.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/prescribed_flow.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  struct Summary
  {
    unsigned int steps = 0, linear_iterations = 0;
    double       pressure = 0., volume = 0., velocity_error = 0.;
  };

  Summary
  run(MPI_Comm comm, const flow::LinearSolverType linear_solver)
  {
    const auto           mesh = polar_mesh(5., 0.1, 1.3, 8, 1);
    flow::FlowParameters fp;
    fp.Re            = 10.;
    fp.far_field     = flow::FarFieldCondition::potential_correction;
    fp.linear_solver = linear_solver;
    time::StepControl sc;
    sc.adaptive  = true;
    sc.tolerance = 1e-4;
    sc.initial   = 1e-3;
    sc.maximum   = 0.2;
    const flow::PulsatingSphere motion(0.3);
    time::PrescribedFlow        solver_run(
      mesh, fp, sc, motion, [](double) { return 0.; }, comm);
    time::FlowIntegrator &solver = *solver_run.solver;
    solver.set_initial_velocity(flow::PulsatingSphereSolution(
      motion, fp.Re, mesh.outer_radius, 0., fp.far_field, 0.));
    Summary s;
    solver.run(1., [&](const time::StepReport &r) {
      ++s.steps;
      s.linear_iterations += r.linear_iterations;
      s.volume = r.volume;
    });
    s.pressure =
      flow::mean_interface_pressure(solver.navier_stokes(), solver.solution());
    s.velocity_error =
      flow::flow_errors(
        solver.navier_stokes(),
        solver.solution(),
        flow::PulsatingSphereSolution(
          motion, fp.Re, mesh.outer_radius, 0., fp.far_field, solver.time()))
        .velocity_L2;
    return s;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank  = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const Summary      all = run(MPI_COMM_WORLD, flow::LinearSolverType::direct);
  const Summary      gmres = run(MPI_COMM_WORLD, flow::LinearSolverType::gmres);
  const Summary      block = run(MPI_COMM_WORLD, flow::LinearSolverType::block);
  if (rank == 0)
    {
      const Summary one = run(MPI_COMM_SELF, flow::LinearSolverType::direct);
      // The pulsating sphere to 1e-7 relative: ranks and solvers agree to
      // solver tolerance, a discretisation change is far larger.
      std::ofstream out = golden_output(1e-7, 1e-12);
      std::cout << ranks << " ranks: " << all.steps
                << " steps, p = " << all.pressure << ", V = " << all.volume
                << ", u error " << all.velocity_error
                << "\n1 rank: " << one.steps << " steps, p = " << one.pressure
                << ", V = " << one.volume << ", u error " << one.velocity_error
                << "\ngmres: " << gmres.steps << " steps, "
                << gmres.linear_iterations
                << " linear iterations, p = " << gmres.pressure << std::endl;
      const bool same =
        all.steps == one.steps &&
        std::abs(all.pressure - one.pressure) < 1e-8 &&
        std::abs(all.volume - one.volume) < 1e-10 &&
        std::abs(all.velocity_error - one.velocity_error) < 1e-10;
      const bool gmres_same = std::abs(gmres.pressure - all.pressure) < 1e-7 &&
                              std::abs(block.pressure - all.pressure) < 1e-7;
      std::cout << "block: " << block.steps << " steps, "
                << block.linear_iterations
                << " linear iterations, p = " << block.pressure << std::endl;
      out << "interface pressure = " << all.pressure
          << ", volume = " << all.volume
          << ", velocity L2 error = " << all.velocity_error << std::endl;
      out << "ranks > 1: " << (ranks > 1) << std::endl
          << "same as one rank: " << same << std::endl
          << "gmres and block-preconditioned gmres same as direct: "
          << gmres_same << std::endl
          << "velocity error below 1e-3: " << (all.velocity_error < 1e-3)
          << std::endl;
      MBSHELL_CHECK(same && gmres_same && all.velocity_error < 1e-3, "MPI");
    }
}
