// flow_NNNNN.pvtu and flow.pvd (doc/dynamics-outputs.md).

#include <mbshell/postprocess/flow_output.h>
#include <mbshell/time/coupled_bubble.h>

#include "collection_output.h"
#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// flow_NNNNN.pvtu (one .vtu per rank) and flow.pvd at the output
      /// interval; collective (coupled runs only).
      class FlowFieldOutput : public CollectionOutput
      {
      public:
        explicit FlowFieldOutput(const DynamicRun &run);

      private:
        std::string
        write(const unsigned int index) override;
      };
    } // namespace

    FlowFieldOutput::FlowFieldOutput(const DynamicRun &run)
      : CollectionOutput(run, "flow.pvd")
    {
    }

    std::string
    FlowFieldOutput::write(const unsigned int index)
    {
      const auto &solver = run.coupled_bubble().integrator();
      return postprocess::write_flow_fields(solver.navier_stokes(),
                                            solver.mesh_motion(),
                                            solver.solution(),
                                            run.parameters().output.directory,
                                            index);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(FlowFieldOutput,
                                   "flow fields",
                                   50,
                                   ({"flow_*.vtu", "flow_*.pvtu", "flow.pvd"}),
                                   [](const DynamicRun &run) {
                                     return run.is_coupled() &&
                                            run.parameters().flow_fields &&
                                            run.parameters().flow_format ==
                                              FlowFormat::vtu;
                                   })
  } // namespace dynamics
} // namespace mbshell
