#ifndef mbshell_dynamics_postprocessors_collection_output_h
#define mbshell_dynamics_postprocessors_collection_output_h

// The base of the postprocessors that write a file per output and a PVD
// collection of them (shell curves, flow fields).

#include "postprocessor_files.h"

#include <string>
#include <utility>
#include <vector>

namespace mbshell
{
  namespace dynamics
  {
    /// A file per output and the PVD collection of them (rank 0).
    class CollectionOutput : public Postprocessor
    {
    public:
      void
      output(const postprocess::BubbleState &s, const unsigned int index) final;
      void
      save(checkpoint::Out &archive) const override;
      void
      load(checkpoint::In &archive) override;

    protected:
      CollectionOutput(const DynamicRun &run, const std::string &pvd_name);
      /// Write the output index; returns its file name (relative to the
      /// output directory).
      virtual std::string
      write(const unsigned int index) = 0;

      const DynamicRun &run;

    private:
      const std::string                           pvd_name;
      std::vector<std::pair<double, std::string>> records;
    };
  } // namespace dynamics
} // namespace mbshell

#endif
