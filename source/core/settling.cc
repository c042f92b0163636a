// When a run's speed has settled (core/settling.h, doc/sweeps.md).

#include <mbshell/core/settling.h>

#include <algorithm>
#include <cmath>

namespace mbshell
{
  SettlingVerdict
  settling_verdict(const std::vector<double> &period_speeds,
                   const SettlingRule        &rule)
  {
    SettlingVerdict    v;
    const unsigned int k = rule.two_period_means;
    v.periods            = period_speeds.size();
    if (k == 0 || v.periods < 2 * k)
      return v;
    // The k two-period means of the last 2k periods, counted back from the
    // last one.
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    double sum = 0.;
    for (unsigned int j = 0; j < k; ++j)
      {
        const double m = 0.5 * (period_speeds[v.periods - 2 * j - 1] +
                                period_speeds[v.periods - 2 * j - 2]);
        lowest         = std::min(lowest, m);
        highest        = std::max(highest, m);
        sum += m;
      }
    v.u           = sum / k;
    v.uncertainty = 0.5 * (highest - lowest);
    v.settled     = v.periods + 1e-9 >= rule.minimum_periods &&
                highest - lowest <= std::max(rule.tolerance * std::abs(v.u),
                                             rule.absolute_tolerance);
    return v;
  }
} // namespace mbshell
