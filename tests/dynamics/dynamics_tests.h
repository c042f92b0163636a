#ifndef mbshell_tests_dynamics_dynamics_tests_h
#define mbshell_tests_dynamics_dynamics_tests_h

// Shared set-up of the coupled-bubble tests: the Case I scene at 1 MHz, the
// coupled bubble on a given mesh with fixed steps, and the reduced spherical
// model under the same forcing as the oracle.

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
  };

  /// The initial shell coefficients on a curve (default: the reference
  /// shape, stress-free).
  using InitialShape =
    std::function<dealii::Vector<double>(const shell::BSplineCurve &)>;

  /// A coupled run of the Case I bubble (or a variant of the case), by
  /// default the perfect sphere.
  struct SphereRun
  {
    SphereRun(const PhysicalParameters              &physical,
              const Forcing                         &forcing,
              const Resolution                      &r,
              const time::StepControl               &steps,
              MPI_Comm                               comm,
              const shell::ReferenceShapeParameters &shape         = {},
              const std::string                     &linear_solver = "gmres",
              const InitialShape                    &initial_shape = {})
      : scales(physical)
      , curve(r.shell_elements)
      , scene(curve, scales, shape)
    {
      flow::ExteriorMeshParameters mesh;
      mesh.outer_radius    = r.outer_radius;
      mesh.first_cell      = r.first_cell;
      mesh.growth          = r.growth;
      mesh.interface_faces = r.interface_faces;
      mesh.refinements     = r.refinements;
      flow::FlowParameters fp;
      fp.linear_solver = linear_solver;
      bubble           = std::make_unique<time::CoupledBubble>(scene.model,
                                                     shape,
                                                     initial_gas_pressure(),
                                                     scales,
                                                     forcing,
                                                     mesh,
                                                     fp,
                                                     steps,
                                                     initial_shape ?
                                                                 initial_shape(curve) :
                                                                 scene.shape.q,
                                                     comm);
    }

    double
    initial_gas_pressure() const
    {
      return scene.shape.initial_gas_pressure(scales.P_st,
                                              1. / scales.We,
                                              scales.gamma);
    }

    /// The reduced model of the same sphere (same laws and gas).
    reduced::SphericalBubble
    reduced_model() const
    {
      return reduced::SphericalBubble(scene.material,
                                      scales.Re,
                                      scales.gamma,
                                      initial_gas_pressure());
    }

    const Scales                         scales;
    const shell::BSplineCurve            curve;
    const statics::StaticScene           scene;
    std::unique_ptr<time::CoupledBubble> bubble;
  };

  inline time::StepControl
  fixed_steps(const double dt)
  {
    time::StepControl sc;
    sc.adaptive = false;
    sc.initial = sc.maximum = dt;
    sc.minimum              = 1e-3 * dt;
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
