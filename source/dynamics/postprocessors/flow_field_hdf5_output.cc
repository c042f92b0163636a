// flow_NNNNN.h5 and flow.xdmf (doc/dynamics-outputs.md).

#include <deal.II/base/data_out_base.h>

#include <mbshell/postprocess/flow_output.h>
#include <mbshell/time/coupled_bubble.h>

#include <boost/serialization/vector.hpp>

#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// The flow fields as HDF5 with an XDMF time series (Output/Flow
      /// format = hdf5).
      class FlowFieldHdf5Output : public Postprocessor
      {
      public:
        explicit FlowFieldHdf5Output(const DynamicRun &run);
        void
        output(const postprocess::BubbleState &s,
               const unsigned int              index) override;
        void
        save(checkpoint::Out &archive) const override;
        void
        load(checkpoint::In &archive) override;

      private:
        const DynamicRun              &run;
        std::vector<dealii::XDMFEntry> entries;
      };
    } // namespace

    FlowFieldHdf5Output::FlowFieldHdf5Output(const DynamicRun &run)
      : run(run)
    {
    }

    void
    FlowFieldHdf5Output::output(const postprocess::BubbleState &s,
                                const unsigned int              index)
    {
      const auto &solver = run.coupled_bubble().integrator();
      postprocess::write_flow_fields_hdf5(solver.navier_stokes(),
                                          solver.mesh_motion(),
                                          solver.solution(),
                                          run.parameters().output.directory,
                                          index,
                                          s.t * run.scales().time * 1e6,
                                          entries);
    }

    void
    FlowFieldHdf5Output::save(checkpoint::Out &archive) const
    {
      archive << entries;
    }

    void
    FlowFieldHdf5Output::load(checkpoint::In &archive)
    {
      archive >> entries;
    }

    MBSHELL_REGISTER_POSTPROCESSOR(FlowFieldHdf5Output,
                                   "flow fields HDF5",
                                   55,
                                   ({"flow_*.h5", "flow.xdmf"}),
                                   [](const DynamicRun &run) {
                                     return run.is_coupled() &&
                                            run.parameters().flow_fields &&
                                            run.parameters().flow_format ==
                                              FlowFormat::hdf5;
                                   })
  } // namespace dynamics
} // namespace mbshell
