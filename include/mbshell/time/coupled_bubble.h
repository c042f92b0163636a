#ifndef mbshell_time_coupled_bubble_h
#define mbshell_time_coupled_bubble_h

#include <deal.II/distributed/tria.h>

#include <mbshell/core/forcing.h>
#include <mbshell/core/physical_parameters.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/shell_coupling.h>
#include <mbshell/time/flow_integrator.h>

#include <memory>

namespace mbshell
{
  namespace time
  {
    /**
     * The coupled bubble of a dynamic run (doc/coupling.md): the shell with
     * its gas as the coupling unknowns of the flow, the mesh following the
     * shell, the far-field pressure of the forcing, and the liquid at rest
     * at the initial ambient pressure, on the exterior mesh it owns.
     * Everything a dynamic run or a test needs to advance it and read it.
     */
    class CoupledBubble
    {
    public:
      CoupledBubble(const shell::ShellModel               &model,
                    const shell::ReferenceShapeParameters &labels,
                    const double                           P_G0,
                    const Scales                          &scales,
                    const Forcing                         &forcing,
                    const flow::ExteriorMeshParameters    &mesh_parameters,
                    flow::FlowParameters                   flow_parameters,
                    const StepControl                     &step_control,
                    const dealii::Vector<double>          &q0,
                    MPI_Comm                               comm);

      FlowIntegrator &
      integrator()
      {
        return *solver;
      }
      const FlowIntegrator &
      integrator() const
      {
        return *solver;
      }
      const flow::ShellCoupling &
      coupling() const
      {
        return shell_coupling;
      }
      /// The shell coefficients of the newest level.
      dealii::Vector<double>
      shape() const;
      /// Radius of the sphere of the shell's volume.
      double
      equivalent_radius() const;

    private:
      const Forcing                                   forcing;
      const double                                    P_st;
      const flow::ShellCoupling                       shell_coupling;
      const flow::ShellMotion                         motion;
      dealii::parallel::distributed::Triangulation<2> tria;
      std::unique_ptr<FlowIntegrator>                 solver;
    };
  } // namespace time
} // namespace mbshell

#endif
