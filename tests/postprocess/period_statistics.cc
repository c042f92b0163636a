// The per-period statistics of a dynamic run (postprocess::PeriodStatistics)
// on a signal whose answers are known exactly: z_cm = U t + 0.01 sin(t),
// F_P = 1 + cos(t), V/V0 = 1 - 0.1 sin(t), a_n = n sin(t), sampled with a
// step that does not divide the period (the period ends fall between
// samples). Per period: dz = 2 pi U exactly (the sine part returns; linear
// interpolation to the ends is exact for the linear part and errs by
// O(dt^2) in the sine), mean F_P = 1 to the trapezoidal error, V extremes
// 0.9 and 1.1 to the sampling, the time of maximum compression near
// pi/2 + 2 pi k. A step that lands on the ends reproduces them exactly.

#include <mbshell/postprocess/period_table.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "../tests.h"

using namespace mbshell;

namespace
{
  postprocess::BubbleState
  sample(const double t, const double U)
  {
    postprocess::BubbleState s;
    s.t         = t;
    s.z_cm      = U * t + 0.01 * std::sin(t);
    s.F_P       = 1. + std::cos(t);
    s.F_V       = -s.F_P;
    s.V_over_V0 = 1. - 0.1 * std::sin(t);
    for (unsigned int n = 0; n < 7; ++n)
      s.a[n] = n * std::sin(t);
    return s;
  }

  std::vector<postprocess::PeriodSummary>
  run(const double dt, const double t_end, const double U)
  {
    postprocess::PeriodStatistics           stats(2. * M_PI);
    std::vector<postprocess::PeriodSummary> periods;
    for (unsigned int k = 0; k * dt <= t_end + 1e-12; ++k)
      for (const auto &p : stats.add(sample(k * dt, U)))
        periods.push_back(p);
    return periods;
  }
} // namespace

int
main()
{
  // Errors of the sampled statistics, compared to 1e-6 relative.
  std::ofstream out = golden_output(1e-6, 1e-14);
  const double  U   = 0.05;
  const double  T   = 2. * M_PI;
  // 37.3 steps per period: the ends fall between samples.
  const double dt      = T / 37.3;
  const auto   periods = run(dt, 3.2 * T, U);
  MBSHELL_CHECK(periods.size() == 3, periods.size() << " periods");
  double e_dz = 0., e_F = 0., e_V = 0., e_tmin = 0., e_a = 0.;
  for (const auto &p : periods)
    {
      MBSHELL_CHECK(std::abs(p.t_start - (p.index - 1) * T) < 1e-12 &&
                      std::abs(p.t_end - p.index * T) < 1e-12,
                    "period " << p.index << " ends " << p.t_start << " "
                              << p.t_end);
      e_dz = std::max(e_dz, std::abs(p.dz_cm / (U * T) - 1.));
      e_F  = std::max(e_F, std::abs(p.F_P_mean - 1.));
      MBSHELL_CHECK(std::abs(p.F_V_mean + p.F_P_mean) < 1e-14, "F_V");
      e_V = std::max({e_V, std::abs(p.V_min - 0.9), std::abs(p.V_max - 1.1)});
      e_tmin =
        std::max(e_tmin,
                 std::abs(p.t_max_compression - (0.25 + p.index - 1) * T));
      for (unsigned int n = 2; n <= 6; ++n)
        e_a = std::max(
          {e_a, std::abs(p.a_min[n - 2] + n), std::abs(p.a_max[n - 2] - n)});
    }
  out << "steps not on the period ends (T/37.3), 3 periods:" << std::endl
      << "max |dz/(U T) - 1| = " << e_dz << std::endl
      << "max |mean F_P - 1| = " << e_F << std::endl
      << "max V extreme error = " << e_V << std::endl
      << "max |t_max_compression - (k + 1/4) T| = " << e_tmin << std::endl
      << "max a_n extreme error = " << e_a << std::endl;
  // The bounds: interpolation of 0.01 sin(t) over a step (dt^2/8 * 0.01),
  // the trapezoidal rule of cos over a period with the ends interpolated,
  // and the sampling of the extremes (half a step).
  MBSHELL_CHECK(e_dz < 0.01 * dt * dt / 8. / (U * T) * 2. + 1e-12, "dz");
  MBSHELL_CHECK(e_F < dt * dt, "mean F_P");
  MBSHELL_CHECK(e_V < 0.1 * dt * dt && e_tmin <= 0.5 * dt + 1e-12, "V");
  MBSHELL_CHECK(e_a < 6. * dt * dt / 8. + 1e-12, "a_n extremes " << e_a);

  // Steps that land on the ends: exact to round-off.
  const auto landed = run(T / 40., 2. * T, U);
  MBSHELL_CHECK(landed.size() == 2, landed.size() << " periods");
  double e_landed = 0.;
  for (const auto &p : landed)
    e_landed = std::max(e_landed, std::abs(p.dz_cm / (U * T) - 1.));
  out << "steps on the period ends (T/40), 2 periods: max |dz/(U T) - 1| = "
      << e_landed << std::endl;
  MBSHELL_CHECK(e_landed < 1e-12, "landed dz " << e_landed);
}
