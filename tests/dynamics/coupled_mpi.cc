// MPI: the dimpled Case I bubble (north dimple, 1 MHz, eps = 0.5, adaptive
// BDF2, a fifth of a period) on all ranks against the same run on rank 0
// alone (MPI_COMM_SELF): the same accepted steps and the same time series
// of the equivalent radius, centroid, P2 mode and pressure force to solver
// tolerance. The shell unknowns live on the last rank and are ghosted on
// all, so this exercises the distributed coupling rows. Also the direct
// solver against the GMRES one (lagged factorisation) on all ranks.

#include <mbshell/postprocess/time_series.h>

#include <fstream>

#include "../tests.h"

#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  std::vector<std::array<double, 5>>
  series(MPI_Comm comm, const flow::LinearSolverType linear_solver)
  {
    const PhysicalParameters physical;
    Forcing                  forcing;
    forcing.amplitude = 0.5;
    forcing.periods   = 0.2;
    shell::ReferenceShapeParameters dimple;
    dimple.location = shell::ReferenceShapeParameters::Location::north;
    time::StepControl sc;
    sc.tolerance = 1e-4;
    sc.initial   = 1e-3;
    sc.maximum   = 0.1;
    SphereRun run(
      physical, forcing, Resolution(), sc, comm, dimple, linear_solver);
    std::vector<std::array<double, 5>> s;
    const double z0 = run.scene.model.centroid_z(run.scene.shape.q);
    run.bubble->integrator().run(
      forcing.end_time(), [&](const time::StepReport &r) {
        const auto &solver = run.bubble->integrator();
        const auto  state =
          postprocess::shape_state(run.scene.model, run.bubble->shape(), z0);
        const auto F = flow::interface_integrals(solver.navier_stokes(),
                                                 solver.last_step_data(),
                                                 solver.solution());
        s.push_back({{r.t, state.R_eq, state.z_cm, state.a[2], F.F_P}});
      });
    return s;
  }

  double
  max_difference(const std::vector<std::array<double, 5>> &a,
                 const std::vector<std::array<double, 5>> &b)
  {
    if (a.size() != b.size())
      return 1.;
    double d = 0.;
    for (unsigned int i = 0; i < a.size(); ++i)
      for (unsigned int c = 0; c < 5; ++c)
        d = std::max(d, std::abs(a[i][c] - b[i][c]));
    return d;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int                       rank =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int ranks =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const auto all   = series(MPI_COMM_WORLD, flow::LinearSolverType::direct);
  const auto gmres = series(MPI_COMM_WORLD, flow::LinearSolverType::gmres);
  if (rank == 0)
    {
      const auto one = series(MPI_COMM_SELF, flow::LinearSolverType::direct);
      // The final state to 1e-6 relative (ranks and solvers agree to 1e-8).
      std::ofstream out      = golden_output(1e-6, 1e-13);
      const double  d_ranks  = max_difference(all, one);
      const double  d_solver = max_difference(all, gmres);
      std::cout << ranks << " ranks: " << all.size()
                << " steps, 1 rank: " << one.size() << " steps, max difference "
                << d_ranks << "; gmres: " << gmres.size()
                << " steps, max difference " << d_solver << "; final z_cm "
                << all.back()[2] << ", a2 " << all.back()[3] << std::endl;
      out << "final t = " << all.back()[0] << ", R_eq = " << all.back()[1]
          << ", z_cm = " << all.back()[2] << ", a2 = " << all.back()[3]
          << ", F_P = " << all.back()[4] << std::endl;
      out << "ranks > 1: " << (ranks > 1) << std::endl
          << "same time series as one rank (1e-8): " << (d_ranks < 1e-8)
          << std::endl
          << "gmres same as direct (1e-7): " << (d_solver < 1e-7) << std::endl
          << "the dimple moves the centroid: "
          << (std::abs(all.back()[2]) > 1e-6) << std::endl;
      MBSHELL_CHECK(ranks > 1 && d_ranks < 1e-8 && d_solver < 1e-7 &&
                      std::abs(all.back()[2]) > 1e-6,
                    "MPI");
    }
}
