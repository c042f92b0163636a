#ifndef mbshell_time_prescribed_flow_h
#define mbshell_time_prescribed_flow_h

#include <deal.II/distributed/tria.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/time/flow_integrator.h>

#include <functional>
#include <memory>

namespace mbshell
{
  namespace time
  {
    /// The liquid around a boundary of prescribed motion on its own
    /// exterior mesh (verification problems and benchmarks).
    struct PrescribedFlow
    {
      PrescribedFlow(const flow::ExteriorMeshParameters  &mesh,
                     const flow::FlowParameters          &flow_parameters,
                     const StepControl                   &step_control,
                     const flow::PrescribedMotion        &motion,
                     const std::function<double(double)> &P_inf,
                     MPI_Comm                             comm)
        : triangulation(comm)
      {
        flow::make_exterior_mesh(triangulation, mesh);
        solver = std::make_unique<FlowIntegrator>(
          triangulation, flow_parameters, step_control, motion, P_inf);
      }

      dealii::parallel::distributed::Triangulation<2> triangulation;
      std::unique_ptr<FlowIntegrator>                 solver;
    };
  } // namespace time
} // namespace mbshell

#endif
