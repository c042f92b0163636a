// The pulsating sphere R = 1 + a sin t of the flow benchmarks: a liquid
// started from the exact truncated solution and run to end_time with its
// steps, Newton and linear iterations and wall time counted.
#ifndef mbshell_benchmarks_pulsating_run_h
#define mbshell_benchmarks_pulsating_run_h

#include <deal.II/base/timer.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/time/prescribed_flow.h>

#include <memory>

/// The benchmarks' liquid: R_inf = 5, a first cell of 0.1 growing by 1.3,
/// 8 interface faces, refined globally.
inline mbshell::flow::ExteriorMeshParameters
pulsating_mesh(const unsigned int refinements)
{
  mbshell::flow::ExteriorMeshParameters mesh;
  mesh.outer_radius    = 5.;
  mesh.first_cell      = 0.1;
  mesh.growth          = 1.3;
  mesh.interface_faces = 8;
  mesh.refinements     = refinements;
  return mesh;
}

/// Re = 10 with the plain traction far field.
inline mbshell::flow::FlowParameters
pulsating_flow(const mbshell::flow::LinearSolverType linear_solver)
{
  mbshell::flow::FlowParameters fp;
  fp.Re            = 10.;
  fp.far_field     = mbshell::flow::FarFieldCondition::traction;
  fp.linear_solver = linear_solver;
  return fp;
}

struct PulsatingRun
{
  mbshell::flow::PulsatingSphere                 motion;
  std::unique_ptr<mbshell::time::PrescribedFlow> run;
  unsigned int steps = 0, newton = 0, linear = 0;
  double       seconds = 0.;

  PulsatingRun(const mbshell::flow::ExteriorMeshParameters &mesh,
               const mbshell::flow::FlowParameters         &fp,
               const mbshell::time::StepControl            &sc,
               const double                                 amplitude,
               const double                                 end_time,
               dealii::TimerOutput                         &timer)
    : motion(amplitude)
  {
    dealii::Timer wall;
    run = std::make_unique<mbshell::time::PrescribedFlow>(
      mesh, fp, sc, motion, [](double) { return 0.; }, MPI_COMM_WORLD);
    mbshell::time::FlowIntegrator &solver = *run->solver;
    solver.set_timer(&timer);
    solver.set_initial_velocity(exact(fp, mesh, 0.));
    solver.run(end_time, [&](const mbshell::time::StepReport &r) {
      ++steps;
      newton += r.newton_iterations;
      linear += r.linear_iterations;
    });
    seconds = wall.wall_time();
  }

  const mbshell::time::FlowIntegrator &
  solver() const
  {
    return *run->solver;
  }

  /// The exact solution with the plain traction far field at time t.
  mbshell::flow::PulsatingSphereSolution
  exact(const mbshell::flow::FlowParameters         &fp,
        const mbshell::flow::ExteriorMeshParameters &mesh,
        const double                                 t) const
  {
    return mbshell::flow::PulsatingSphereSolution(
      motion,
      fp.Re,
      mesh.outer_radius,
      0.,
      mbshell::flow::FarFieldCondition::traction,
      t);
  }
};

#endif
