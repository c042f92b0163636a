// MPI: the dimpled Case I bubble (north dimple, 1 MHz, eps = 0.5, adaptive
// BDF2, a fifth of a period) on all ranks against the same run on rank 0
// alone (MPI_COMM_SELF): the same accepted steps and the same time series
// of the equivalent radius, centroid, P2 mode and pressure force to solver
// tolerance. The shell unknowns live on the last rank and are ghosted on
// all, so this exercises the distributed coupling rows. Also the direct
// solver against the GMRES one (lagged factorisation) on all ranks, and
// against GMRES with the coupled block preconditioner (the liquid's block
// preconditioner and the shell's Schur complement). Its GMRES iterations
// per Newton iteration (21.5 on two ranks) tell a right Schur complement
// from wrong ones: 26.1 with the shell's block alone in place of it, 24.0
// without the liquid's residual in the shell's right-hand side, 34.8 with
// the sign of the liquid's part flipped. The solutions agree either way,
// since GMRES is run to its tolerance (or falls back on a factorisation).

#include <mbshell/postprocess/time_series.h>

#include <fstream>

#include "../tests.h"

#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  struct Series
  {
    std::vector<std::array<double, 5>> values;
    unsigned int                       newton = 0, linear = 0;
  };

  Series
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
    Series       s;
    const double z0 = run.scene.model.centroid_z(run.scene.shape.q);
    run.bubble->integrator().run(
      forcing.end_time(), [&](const time::StepReport &r) {
        const auto &solver = run.bubble->integrator();
        const auto  state =
          postprocess::shape_state(run.scene.model, run.bubble->shape(), z0);
        const auto F = flow::interface_integrals(solver.navier_stokes(),
                                                 solver.last_step_data(),
                                                 solver.solution());
        s.values.push_back({{r.t, state.R_eq, state.z_cm, state.a[2], F.F_P}});
        s.newton += r.newton_iterations;
        s.linear += r.linear_iterations;
      });
    return s;
  }

  double
  max_difference(const Series &sa, const Series &sb)
  {
    const auto &a = sa.values, &b = sb.values;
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
  const auto block = series(MPI_COMM_WORLD, flow::LinearSolverType::block);
  if (rank == 0)
    {
      const auto one = series(MPI_COMM_SELF, flow::LinearSolverType::direct);
      // The final state to 1e-6 relative (ranks and solvers agree to 1e-8).
      std::ofstream out              = golden_output(1e-6, 1e-13);
      const double  d_ranks          = max_difference(all, one);
      const double  d_solver         = max_difference(all, gmres);
      const double  d_block          = max_difference(all, block);
      const double  block_iterations = double(block.linear) / block.newton;
      std::cout << ranks << " ranks: " << all.values.size()
                << " steps, 1 rank: " << one.values.size() << " steps, max difference "
                << d_ranks << "; gmres: " << gmres.values.size()
                << " steps, max difference " << d_solver
                << "; block: " << block.values.size()
                << " steps, max difference " << d_block << ", "
                << block_iterations << " GMRES iterations per Newton iteration"
                << "; final z_cm " << all.values.back()[2] << ", a2 "
                << all.values.back()[3] << std::endl;
      const auto &last = all.values.back();
      out << "final t = " << last[0] << ", R_eq = " << last[1]
          << ", z_cm = " << last[2] << ", a2 = " << last[3]
          << ", F_P = " << last[4] << std::endl;
      out << "ranks > 1: " << (ranks > 1) << std::endl
          << "same time series as one rank (1e-8): " << (d_ranks < 1e-8)
          << std::endl
          << "gmres same as direct (1e-7): " << (d_solver < 1e-7) << std::endl
          << "block-preconditioned gmres same as direct (1e-7): "
          << (d_block < 1e-7) << std::endl
          << "block: fewer than 23.5 GMRES iterations per Newton iteration: "
          << (block_iterations < 23.5) << std::endl
          << "the dimple moves the centroid: " << (std::abs(last[2]) > 1e-6)
          << std::endl;
      MBSHELL_CHECK(ranks > 1 && d_ranks < 1e-8 && d_solver < 1e-7 &&
                      d_block < 1e-7 && block_iterations < 23.5 &&
                      std::abs(last[2]) > 1e-6,
                    "MPI");
    }
}
