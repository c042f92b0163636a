#ifndef mbshell_tests_dynamics_dynamics_tests_h
#define mbshell_tests_dynamics_dynamics_tests_h

// Shared set-up of the coupled-bubble tests: the Case I scene at 1 MHz, the
// coupled bubble on a given mesh with fixed steps, and the reduced spherical
// model under the same forcing as the oracle.

#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/reduced/spherical_bubble.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/static_scene.h>
#include <mbshell/time/coupled_bubble.h>

#include <cmath>
#include <functional>
#include <memory>

namespace dynamics_tests
{
  using namespace mbshell;

  struct Resolution
  {
    unsigned int shell_elements  = 8;
    unsigned int interface_faces = 16;
    unsigned int refinements     = 0;
    double       outer_radius    = 10.;
    double       first_cell      = 0.05;
    double       growth          = 1.3;
    double       pole_grading    = 0.; // of the interface faces
  };

  /// The initial shell coefficients on a curve (default: the reference
  /// shape, stress-free).
  using InitialShape = dynamics::InitialShape;

  /**
   * A coupled run of the Case I bubble (or a variant of the case), by
   * default the perfect sphere, built as mbshell-dynamics builds it
   * (dynamics::DynamicRun); the tests drive its integrator themselves.
   */
  struct SphereRun
  {
    SphereRun(const PhysicalParameters              &physical,
              const Forcing                         &forcing,
              const Resolution                      &r,
              const time::StepControl               &steps,
              MPI_Comm                               comm,
              const shell::ReferenceShapeParameters &shape = {},
              const flow::LinearSolverType           linear_solver =
                flow::LinearSolverType::gmres,
              const InitialShape &initial_shape = {})
      : run(parameters(physical, forcing, r, steps, shape, linear_solver),
            comm,
            initial_shape)
      , scales(run.scales())
      , scene(run.scene())
      , bubble(&run.coupled_bubble())
    {
    }

    static dynamics::DynamicParameters
    parameters(const PhysicalParameters              &physical,
               const Forcing                         &forcing,
               const Resolution                      &r,
               const time::StepControl               &steps,
               const shell::ReferenceShapeParameters &shape,
               const flow::LinearSolverType           linear_solver)
    {
      dynamics::DynamicParameters p;
      p.physical             = physical;
      p.forcing              = forcing;
      p.shape                = shape;
      p.shell.n_elements     = r.shell_elements;
      p.mesh.outer_radius    = r.outer_radius;
      p.mesh.first_cell      = r.first_cell;
      p.mesh.growth          = r.growth;
      p.mesh.interface_faces = r.interface_faces;
      p.mesh.refinements     = r.refinements;
      p.mesh.pole_grading    = r.pole_grading;
      p.flow.linear_solver   = linear_solver;
      p.steps                = steps;
      p.model                = dynamics::Model::coupled;
      p.output.test_mode     = true;
      return p;
    }

    double
    initial_gas_pressure() const
    {
      return run.initial_gas_pressure();
    }

    /// The reduced model of the same sphere (same laws and gas).
    reduced::SphericalBubble
    reduced_model() const
    {
      return run.reduced_model();
    }

    dynamics::DynamicRun        run;
    const Scales               &scales;
    const statics::StaticScene &scene;
    time::CoupledBubble        *bubble;
  };

  inline time::StepControl
  fixed_steps(const double dt)
  {
    time::StepControl sc;
    sc.adaptive = false;
    sc.initial = sc.maximum = dt;
    sc.minimum              = 1e-3 * dt;
    // The tests take exactly their steps (orders of convergence, coarse
    // plumbing runs).
    sc.breathing_mode_limit = false;
    return sc;
  }

  /// max over the accepted steps of |R - R_reduced| (units of R0), the
  /// reduced model integrated to each step's time; calls observe(t, R).
  inline double
  max_radius_error(SphereRun                                 &run,
                   const Forcing                             &forcing,
                   const std::function<void(double, double)> &observe = {})
  {
    const reduced::SphericalBubble bubble = run.reduced_model();
    reduced::RadialIntegrator      oracle(bubble,
                                     forcing,
                                     run.scales.P_st,
                                     reduced::RadialState());
    double                         error = 0.;
    run.bubble->integrator().run(
      forcing.end_time(), [&](const time::StepReport &r) {
        oracle.advance_to(r.t);
        const double R = run.bubble->equivalent_radius();
        error          = std::max(error, std::abs(R - oracle.state().R));
        if (observe)
          observe(r.t, R);
      });
    return error;
  }
} // namespace dynamics_tests

#endif
