#ifndef mbshell_core_settling_h
#define mbshell_core_settling_h

#include <limits>
#include <string>
#include <vector>

namespace mbshell
{
  /**
   * When a run's swimming speed has settled (doc/sweeps.md, "Settling"):
   * the last 2k completed periods are taken as k two-period means (whole
   * cycles, so that a period-doubled response counts as steady); the speed
   * has settled when they agree, max - min <= max(tolerance |mean|,
   * absolute tolerance), and at least the minimum number of periods has
   * run. The settled speed is their mean, its uncertainty half their
   * range.
   */
  struct SettlingRule
  {
    unsigned int two_period_means   = 3;
    double       tolerance          = 0.02; // relative to the mean
    double       absolute_tolerance = 1e-3; // m/s, for slow runs
    double       minimum_periods    = 10.;
    double       maximum_periods    = 30.; // the duration of "until settled"
  };

  /// The rule applied to a run's per-period mean speeds (m/s, in order).
  struct SettlingVerdict
  {
    bool         settled = false;
    unsigned int periods = 0; // the completed periods it looked at
    /// The mean of the last 2k periods and half the range of their k
    /// two-period means (NaN with fewer than 2k periods).
    double u           = std::numeric_limits<double>::quiet_NaN();
    double uncertainty = std::numeric_limits<double>::quiet_NaN();
  };

  SettlingVerdict
  settling_verdict(const std::vector<double> &period_speeds,
                   const SettlingRule        &rule);
} // namespace mbshell

#endif
