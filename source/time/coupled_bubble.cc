#include <deal.II/base/function.h>

#include <mbshell/time/coupled_bubble.h>

#include <cmath>

namespace mbshell
{
  namespace time
  {
    CoupledBubble::CoupledBubble(
      const shell::ShellModel               &model,
      const shell::ReferenceShapeParameters &labels,
      const double                           P_G0,
      const Scales                          &scales,
      const Forcing                         &forcing,
      const flow::ExteriorMeshParameters    &mesh_parameters,
      flow::FlowParameters                   flow_parameters,
      const StepControl                     &step_control,
      const dealii::Vector<double>          &q0,
      MPI_Comm                               comm)
      : forcing(forcing)
      , P_st(scales.P_st)
      , shell_coupling(model, labels, P_G0, scales.gamma)
      , motion(shell_coupling, q0)
      , tria(comm)
    {
      flow::make_exterior_mesh(tria, mesh_parameters);
      flow_parameters.Re = scales.Re;
      solver             = std::make_unique<FlowIntegrator>(
        tria,
        flow_parameters,
        step_control,
        motion,
        shell_coupling,
        q0,
        [this](const double t) {
          return this->forcing.far_field_pressure(t, P_st);
        });
      // At rest in equilibrium with the initial ambient pressure.
      solver->set_initial_velocity(
        dealii::Functions::ConstantFunction<2>(std::vector<double>{
          0., 0., P_st * (1. + forcing.initial_overpressure())}));
    }

    dealii::Vector<double>
    CoupledBubble::shape() const
    {
      return solver->navier_stokes().extra_values(solver->solution());
    }

    double
    CoupledBubble::equivalent_radius() const
    {
      return std::cbrt(3. * shell_coupling.volume(shape(), nullptr) /
                       (4. * M_PI));
    }
  } // namespace time
} // namespace mbshell
