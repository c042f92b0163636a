#ifndef mbshell_core_progress_h
#define mbshell_core_progress_h

#include <chrono>
#include <ostream>

namespace mbshell
{
  /**
   * One progress line per call: percent done, simulated time (dimensionless
   * and in microseconds), wall time and the estimated time to the end by
   * linear extrapolation. In test mode only the first two are printed, so
   * that the output is deterministic.
   */
  class ProgressReport
  {
  public:
    ProgressReport(std::ostream &out,
                   const double  t_end,
                   const double  time_unit_us,
                   const bool    test_mode);

    void
    line(const double t) const;
    /// A resumed run: the rate and the ETA count from time t, now.
    void
    restart_at(const double t);

  private:
    std::ostream                         &out;
    const double                          t_end;
    const double                          time_unit_us;
    const bool                            test_mode;
    std::chrono::steady_clock::time_point start;
    double                                t_start = 0.;
  };
} // namespace mbshell

#endif
