// periods.csv: one row per forcing period (doc/dynamics-outputs.md).

#include <mbshell/postprocess/period_table.h>

#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// periods.csv: one row per completed forcing period (rank 0).
      class PeriodTableOutput : public Postprocessor
      {
      public:
        explicit PeriodTableOutput(const DynamicRun &run);
        void
        step(const postprocess::BubbleState &s) override;
        void
        save(checkpoint::Out &archive) const override;
        void
        load(checkpoint::In &archive) override;

      private:
        postprocess::PeriodStatistics                   statistics;
        std::unique_ptr<postprocess::PeriodTableWriter> writer;
      };
    } // namespace

    PeriodTableOutput::PeriodTableOutput(const DynamicRun &run)
      : statistics(2. * numbers::PI)
    {
      if (run.is_root())
        writer = std::make_unique<postprocess::PeriodTableWriter>(
          in_output_directory(run, "periods.csv"),
          run.scales(),
          run.parameters().output.resume);
    }

    void
    PeriodTableOutput::save(checkpoint::Out &archive) const
    {
      const std::uintmax_t rows = writer->table().position();
      archive << statistics << rows;
    }

    void
    PeriodTableOutput::load(checkpoint::In &archive)
    {
      std::uintmax_t rows;
      archive >> statistics >> rows;
      if (writer)
        writer->table().truncate(rows);
    }

    void
    PeriodTableOutput::step(const postprocess::BubbleState &s)
    {
      for (const auto &period : statistics.add(s))
        if (writer)
          writer->write(period);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(PeriodTableOutput,
                                   "period table",
                                   20,
                                   ({"periods.csv"}),
                                   [](const DynamicRun &) { return true; })
  } // namespace dynamics
} // namespace mbshell
