#ifndef mbshell_postprocess_period_table_h
#define mbshell_postprocess_period_table_h

#include <mbshell/core/physical_parameters.h>
#include <mbshell/postprocess/time_series.h>

#include <array>
#include <string>
#include <vector>

namespace mbshell
{
  namespace postprocess
  {
    /// One forcing period of a dynamic run (dimensionless values).
    struct PeriodSummary
    {
      unsigned int          index   = 0; // 1 for the first period
      double                t_start = 0., t_end = 0.;
      double                dz_cm    = 0.; // centroid displacement over it
      double                F_P_mean = 0., F_V_mean = 0.; // time averages
      double                V_min = 0., V_max = 0.;
      std::array<double, 5> a_min{}, a_max{};         // a2..a6
      double                t_max_compression   = 0.; // time of the least V
      double                max_volume_mismatch = 0.; // liquid mesh vs shell

      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &index &t_start &t_end &dz_cm &F_P_mean &F_V_mean &V_min &V_max
          &a_min &a_max &t_max_compression &max_volume_mismatch;
      }
    };

    /**
     * The per-period statistics of a time series: states are added in
     * time order (the steps need not land on the period ends); a period
     * closes with the first state at or after its end. The centroid and
     * the forces are interpolated linearly in time to the period ends and
     * the forces integrated by the trapezoidal rule; extremes are taken
     * over the states inside the period.
     */
    class PeriodStatistics
    {
    public:
      /// period: the forcing period in units of 1/omega (2 pi).
      explicit PeriodStatistics(const double period);

      /// The periods the state completes (usually none).
      std::vector<PeriodSummary>
      add(const BubbleState &s);

      /// The open period (checkpoints).
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &started &previous &current &z_start;
      }

    private:
      void
      begin(const unsigned int index, const double t, const double z);
      void
      fold(const BubbleState &s);
      void
      integrate(const BubbleState &a,
                const BubbleState &b,
                const double       t0,
                const double       t1);

      const double  period;
      bool          started = false;
      BubbleState   previous;
      PeriodSummary current;
      double        z_start = 0.;
    };

    /// The period's mean speed omega R0 dz / T in m/s (dz in R0 over
    /// t_end - t_start in 1/omega); positive along +z.
    double
    mean_speed(const PeriodSummary &p, const Scales &scales);

    /**
     * periods.csv: one row per completed forcing period, SI columns named
     * with their units, each row flushed when written.
     */
    class PeriodTableWriter : public ScaledTableWriter
    {
    public:
      /// append: continue the file of a resumed run (no header).
      PeriodTableWriter(const std::string &filename,
                        const Scales      &scales,
                        const bool         append = false);
      void
      write(const PeriodSummary &p);
    };
  } // namespace postprocess
} // namespace mbshell

#endif
