// the progress lines (doc/dynamics-outputs.md).

#include <mbshell/core/progress.h>

#include <iostream>

#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// One progress line per output (rank 0): percent, simulated time, wall
      /// time and ETA (the last two not in test mode).
      class ProgressOutput : public Postprocessor
      {
      public:
        explicit ProgressOutput(const DynamicRun &run);
        void
        output(const postprocess::BubbleState &s,
               const unsigned int              index) override;
        void
        load(checkpoint::In &archive) override;

      private:
        const DynamicRun               &run;
        std::unique_ptr<ProgressReport> progress;
      };
    } // namespace

    ProgressOutput::ProgressOutput(const DynamicRun &run)
      : run(run)
    {
      if (run.is_root())
        progress =
          std::make_unique<ProgressReport>(std::cout,
                                           run.parameters().forcing.end_time(),
                                           run.scales().time * 1e6,
                                           run.parameters().output.test_mode);
    }

    void
    ProgressOutput::load(checkpoint::In &)
    {
      if (progress)
        progress->restart_at(run.time());
    }

    void
    ProgressOutput::output(const postprocess::BubbleState &s,
                           const unsigned int)
    {
      if (progress)
        progress->line(s.t);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(ProgressOutput,
                                   "progress",
                                   60,
                                   ({}),
                                   [](const DynamicRun &) { return true; })
  } // namespace dynamics
} // namespace mbshell
