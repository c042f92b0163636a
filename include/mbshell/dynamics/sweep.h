#ifndef mbshell_dynamics_sweep_h
#define mbshell_dynamics_sweep_h

#include <mbshell/core/optimum_search.h>
#include <mbshell/core/selection.h>
#include <mbshell/dynamics/dynamic_parameters.h>
#include <mbshell/dynamics/postprocessor.h>
#include <mbshell/postprocess/period_table.h>

#include <boost/serialization/array.hpp>
#include <boost/serialization/string.hpp>

#include <array>
#include <string>
#include <vector>

namespace mbshell
{
  namespace dynamics
  {
    /**
     * A sweep (mbshell-sweep, doc/sweeps.md): the base dynamic run (every
     * entry of mbshell-dynamics, the base class) and the swept forcing
     * frequencies and amplitudes; every pair is one run in its own folder
     * under Output/Directory. In the optimum mode the frequencies are not
     * given but chosen by the search for the largest settled speed
     * (dynamics/frequency_search.h), one search per amplitude.
     */
    struct SweepParameters : DynamicParameters
    {
      enum class Mode
      {
        grid,
        optimum
      };
      static const SelectionNames<Mode> mode_names;
      Mode                              mode = Mode::grid;
      /// Search/Islands: best or every (search.every_island).
      static const SelectionNames<bool> islands_names;
      std::vector<double> frequencies_MHz; // empty: the base frequency
      std::vector<double> amplitudes;      // empty: the base amplitude
      /// The optimum mode's bracket, tolerance and runs (MHz).
      OptimumSearch::Settings search{0.5, 2.5, 0.02, 2, 30, false};
      std::vector<double>     bracket_MHz; // read into search
      /// buckled: the largest |a_n| (n = 2..6) over the run above this.
      double      buckling_threshold = 0.1;
      std::string case_label         = "case"; // the case column

      /// The entries of mbshell-dynamics and the Sweep subsection.
      void
      add_parameters(dealii::ParameterHandler &prm);
      void
      check();
    };

    /// One run of a sweep: its parameters and folder (relative name).
    struct SweepRun
    {
      double            f_MHz = 0., eps = 0.;
      std::string       name;
      DynamicParameters parameters;
      /// The number of time steps, the estimate of its cost.
      double cost = 0.;
    };

    /// The runs of a grid sweep, the most expensive first.
    std::vector<SweepRun>
    plan_sweep(const SweepParameters &p);
    /// The run of a sweep at one frequency and amplitude.
    SweepRun
    sweep_run(const SweepParameters &p, const double f_MHz, const double eps);
    /// The amplitudes of a sweep (the base amplitude if none are listed).
    std::vector<double>
    sweep_amplitudes(const SweepParameters &p);

    /// A row of sweep.csv (SI units).
    struct SweepRow
    {
      double                f_MHz = 0., eps = 0.;
      unsigned int          periods_run = 0;
      double                u_mean = 0., u_std = 0., u_last = 0.; // m/s
      double                z_total_um = 0.;
      double                V_min = 0., V_max = 0.;
      std::array<double, 5> max_abs_a{}; // a2..a6
      unsigned int          dominant_mode = 0;
      bool                  buckled       = false;
      std::string           status;
      /// Where the run ended (the Duration, unless it failed), and why it
      /// failed ("" for ok).
      double stopped_at_periods = 0.;
      double wall_s             = 0.;
      /// The fraction of the run's time with two pieces of the shell
      /// within the contact gap d_hat, and their smallest distance (um).
      double contact_fraction = 0., min_gap_um = 0.;
      /// The settling rule of Forcing/Settling over the run's periods
      /// (core/settling.h): whether it holds at the end, the settled speed
      /// and its uncertainty (m/s, NaN before 2k periods), and why an ok
      /// run stopped: "duration" (a number of periods), "settled" or
      /// "max periods" (until settled); "failed" otherwise.
      bool        settled   = false;
      double      u_settled = 0., u_uncertainty = 0.;
      std::string stop;
      /// The smallest and largest local area stretch lambda_s lambda_phi
      /// of the shell over the run, against its stress-free shape (NaN in
      /// tables of earlier builds): the strain a shell's rupture or
      /// shedding criterion is judged by (doc/operating-map.md).
      double      area_stretch_min = 1., area_stretch_max = 1.;
      std::string diagnosis;

      /// For the gather of the rows to rank 0.
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &f_MHz &eps &periods_run &u_mean &u_std &u_last &z_total_um &V_min
          &V_max &max_abs_a &dominant_mode &buckled &status &stopped_at_periods
            &wall_s &contact_fraction &min_gap_um &settled &u_settled
              &u_uncertainty &stop &area_stretch_min &area_stretch_max
                &diagnosis;
      }
    };

    /**
     * Collects a run's periods and extremes for its sweep.csv row. u_mean
     * and u_std are the mean and the standard deviation of the per-period
     * mean speeds over the second half of the completed periods (at least
     * the last one), u_last the last period's speed; the shell's
     * self-contact: the time within the gap d_hat, weighted by the steps
     * that end in it, and the smallest distance of its pieces; the extremes
     * of the local area stretch, at four points of every shell element at
     * every step.
     */
    class SweepSummary : public Postprocessor
    {
    public:
      SweepSummary(const DynamicRun &run, const double buckling_threshold);
      void
      step(const postprocess::BubbleState &s) override;
      /// The row so far (status and wall time are the caller's).
      SweepRow
      row() const;
      void
      save(checkpoint::Out &archive) const override;
      void
      load(checkpoint::In &archive) override;

    private:
      const DynamicRun                       &run;
      const Scales                            scales;
      const double                            threshold;
      postprocess::PeriodStatistics           statistics;
      std::vector<postprocess::PeriodSummary> periods;
      bool                                    started = false;
      double                                  z0 = 0., z_last = 0.;
      double                                  V_min = 0., V_max = 0.;
      std::array<double, 5>                   max_abs_a{};
      double t_first = 0., t_last = 0., time_in_contact = 0., min_gap = 0.;
      double area_min = 1., area_max = 1.;
    };

    /// sweep.csv: the header and the rows in the order given.
    void
    write_sweep_table(const std::string           &filename,
                      const std::string           &case_label,
                      const std::vector<SweepRow> &rows);
    /// The rows of a table write_sweep_table wrote (throws naming the file
    /// and the line if it is not one); tables of earlier builds are read
    /// too: 27 columns (no area stretches), 23 (nor settled, stop,
    /// u_settled and u_uncertainty), 21 (nor contact_fraction and
    /// min_gap_um) and 19 (nor stopped_at_periods and diagnosis).
    std::vector<SweepRow>
    read_sweep_table(const std::string &filename);
  } // namespace dynamics
} // namespace mbshell

#endif
