// timeseries.csv: one row per state (doc/dynamics-outputs.md).

#include <mbshell/postprocess/time_series.h>

#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// timeseries.csv: one row per state (rank 0).
      class TimeSeriesOutput : public Postprocessor
      {
      public:
        explicit TimeSeriesOutput(const DynamicRun &run);
        void
        step(const postprocess::BubbleState &s) override;
        void
        save(checkpoint::Out &archive) const override;
        void
        load(checkpoint::In &archive) override;

      private:
        std::unique_ptr<postprocess::TimeSeriesWriter> writer;
      };
    } // namespace

    TimeSeriesOutput::TimeSeriesOutput(const DynamicRun &run)
    {
      if (run.is_root())
        writer = std::make_unique<postprocess::TimeSeriesWriter>(
          in_output_directory(run, "timeseries.csv"),
          run.scales(),
          run.parameters().output.resume);
    }

    void
    TimeSeriesOutput::save(checkpoint::Out &archive) const
    {
      const std::uintmax_t rows = writer->table().position();
      archive << rows;
    }

    void
    TimeSeriesOutput::load(checkpoint::In &archive)
    {
      std::uintmax_t rows;
      archive >> rows;
      if (writer)
        writer->table().truncate(rows);
    }

    void
    TimeSeriesOutput::step(const postprocess::BubbleState &s)
    {
      if (writer)
        writer->write(s);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(TimeSeriesOutput,
                                   "time series",
                                   10,
                                   ({"timeseries.csv"}),
                                   [](const DynamicRun &) { return true; })
  } // namespace dynamics
} // namespace mbshell
