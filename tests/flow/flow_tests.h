#ifndef mbshell_tests_flow_flow_tests_h
#define mbshell_tests_flow_flow_tests_h

// Shared set-up of the flow tests.

#include <deal.II/base/function.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/bdf.h>
#include <mbshell/time/prescribed_flow.h>

inline mbshell::flow::ExteriorMeshParameters
polar_mesh(const double       outer_radius,
           const double       first_cell,
           const double       growth,
           const unsigned int interface_faces,
           const unsigned int refinements)
{
  mbshell::flow::ExteriorMeshParameters m;
  m.outer_radius    = outer_radius;
  m.first_cell      = first_cell;
  m.growth          = growth;
  m.interface_faces = interface_faces;
  m.refinements     = refinements;
  return m;
}

inline mbshell::time::StepControl
fixed_steps(const double dt)
{
  mbshell::time::StepControl sc;
  sc.adaptive = false;
  sc.initial = sc.maximum = dt;
  sc.minimum              = 1e-3 * dt;
  return sc;
}

/**
 * The forces on a fixed no-slip sphere in a stream: the velocity far_field
 * imposed on the outer sphere (inflow_only: only where the stream enters,
 * traction where it leaves), the flow started from initial and run to
 * t_end in fixed steps dt, at zero far-field pressure.
 */
inline mbshell::flow::InterfaceIntegrals
forces_on_fixed_sphere(const mbshell::flow::ExteriorMeshParameters &mesh,
                       const mbshell::flow::FlowParameters         &fp,
                       const double                                 dt,
                       dealii::Function<2>                         &far_field,
                       const bool                                   inflow_only,
                       const dealii::Function<2>                   &initial,
                       const double                                 t_end)
{
  class AtRest : public mbshell::flow::PrescribedMotion
  {
  public:
    dealii::Tensor<1, 2>
    displacement(const dealii::Point<2> &, const double) const override
    {
      return dealii::Tensor<1, 2>();
    }
  };
  const AtRest                  fixed;
  mbshell::time::PrescribedFlow run(
    mesh,
    fp,
    fixed_steps(dt),
    fixed,
    [](double) { return 0.; },
    MPI_COMM_WORLD);
  mbshell::time::FlowIntegrator &solver = *run.solver;
  solver.set_far_field_velocity(&far_field, inflow_only);
  solver.set_initial_velocity(initial);
  solver.run(t_end, [](const mbshell::time::StepReport &) {});
  return mbshell::flow::interface_integrals(solver.navier_stokes(),
                                            solver.last_step_data(),
                                            solver.solution());
}

#endif
