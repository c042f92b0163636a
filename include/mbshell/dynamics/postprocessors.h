#ifndef mbshell_dynamics_postprocessors_h
#define mbshell_dynamics_postprocessors_h

#include <deal.II/base/data_out_base.h>

#include <mbshell/core/progress.h>
#include <mbshell/dynamics/postprocessor.h>
#include <mbshell/postprocess/period_table.h>
#include <mbshell/postprocess/resonance.h>
#include <mbshell/postprocess/time_series.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mbshell
{
  namespace dynamics
  {
    class DynamicRun;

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

    /// shell-NNNNN.vtu/.csv and shell.pvd at the output interval (rank 0).
    class ShellCurveOutput : public CollectionOutput
    {
    public:
      explicit ShellCurveOutput(const DynamicRun &run);

    private:
      std::string
      write(const unsigned int index) override;
    };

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
    /**
     * The shell at the maximum compression and the maximum expansion (least
     * and largest volume) of every forcing period, beside the static
     * equilibria at the overpressures +eps and -eps of the forcing's
     * amplitude (rank 0, doc/dynamics-outputs.md): extremes.csv, one row
     * per shape (time, far-field overpressure then, V/V0, the volume
     * centroid z_cm and the pole midpoint z_mid, the modes a2..a6), and
     * extreme-shapes.csv, their x-z curves (lab frame).
     */
    class ExtremeShapesOutput : public Postprocessor
    {
    public:
      explicit ExtremeShapesOutput(const DynamicRun &run);
      void
      step(const postprocess::BubbleState &s) override;
      void
      save(checkpoint::Out &archive) const override;
      void
      load(checkpoint::In &archive) override;

      /// A shape of the period, and its time.
      struct Extreme
      {
        double                 t = 0., V_over_V0 = 0.;
        dealii::Vector<double> q;

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &t &V_over_V0 &q;
        }
      };

    private:
      void
      write(const unsigned int period,
            const std::string &kind,
            const std::string &source,
            const Extreme     &e,
            const double       eps_far);

      const DynamicRun         &run;
      unsigned int              period = 0; // the open one, from 0
      Extreme                   compression, expansion;
      std::unique_ptr<CsvTable> table, curves;
    };

    /**
     * The step response's breathing resonance (rank 0): the equivalent
     * radius R_eq(t) from Resonance/Skip on, its amplitude spectrum and a
     * least-squares damped-oscillation fit (postprocess/resonance.h), in
     * resonance.csv (one row) and spectrum.csv at the end of the run.
     */
    class ResonanceOutput : public Postprocessor
    {
    public:
      explicit ResonanceOutput(const DynamicRun &run);
      void
      step(const postprocess::BubbleState &s) override;
      void
      finish() override;
      void
      save(checkpoint::Out &archive) const override;
      void
      load(checkpoint::In &archive) override;

    private:
      const DynamicRun   &run;
      postprocess::Record record;   // t in us, R_eq / R0
      std::vector<double> steps_us; // accepted step sizes
    };
  } // namespace dynamics
} // namespace mbshell

#endif
