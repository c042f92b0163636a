// The settling rule of Forcing/Duration in periods = until settled
// (core/settling.h) on per-period speed tables whose answers follow by
// hand, with k = 3 two-period means, tolerance 0.02, absolute tolerance
// 1e-3 m/s and at least 10 periods:
// * a period-doubled constant response, 0.8 and 1.2 in turn: the two-period
//   means agree exactly, so it settles at the minimum, 10 periods, at
//   u = 1 with no uncertainty (and not before 2k periods are there);
// * a linear creep u_n = 1 + 0.01 n: the three means span 4 delta = 0.04
//   and their mean is 1 + 0.01 (N - 2.5), so it settles first at N = 103
//   (0.04 <= 0.02 (1 + 0.01 (N - 2.5)), N >= 102.5), with uncertainty 0.02;
// * a slow creep u_n = 1e-4 n settles at the minimum through the absolute
//   tolerance (span 4e-4 m/s), and without it first at N = 203
//   (4e-4 <= 2e-6 (N - 2.5)).

#include <mbshell/core/settling.h>

#include <cmath>
#include <vector>

#include "../tests.h"

using namespace mbshell;

namespace
{
  /// The first number of periods at which the rule holds (0: never).
  unsigned int
  first_settled(const std::vector<double> &u, const SettlingRule &rule)
  {
    for (unsigned int n = 1; n <= u.size(); ++n)
      if (settling_verdict(std::vector<double>(u.begin(), u.begin() + n), rule)
            .settled)
        return n;
    return 0;
  }
} // namespace

int
main()
{
  auto               out = golden_output(1e-9, 1e-12);
  const SettlingRule rule; // k = 3, 0.02, 1e-3 m/s, 10 periods

  std::vector<double> doubled;
  for (unsigned int n = 1; n <= 40; ++n)
    doubled.push_back(n % 2 ? 0.8 : 1.2);
  const auto five =
    settling_verdict({doubled.begin(), doubled.begin() + 5}, rule);
  MBSHELL_CHECK(!five.settled && std::isnan(five.u),
                "five periods are fewer than 2k");
  const auto six =
    settling_verdict({doubled.begin(), doubled.begin() + 6}, rule);
  MBSHELL_CHECK(!six.settled && std::abs(six.u - 1.) < 1e-14,
                "six periods give a mean but are below the minimum");
  const unsigned int n_doubled = first_settled(doubled, rule);
  const auto         v_doubled = settling_verdict(doubled, rule);
  MBSHELL_CHECK(n_doubled == 10, "settled at " << n_doubled);
  MBSHELL_CHECK(std::abs(v_doubled.u - 1.) < 1e-14 &&
                  v_doubled.uncertainty < 1e-14,
                v_doubled.u << " +- " << v_doubled.uncertainty);
  out << "period-doubled: settled at " << n_doubled << ", u = " << v_doubled.u
      << " +- " << v_doubled.uncertainty << std::endl;

  std::vector<double> creep;
  for (unsigned int n = 1; n <= 200; ++n)
    creep.push_back(1. + 0.01 * n);
  const unsigned int n_creep = first_settled(creep, rule);
  MBSHELL_CHECK(n_creep == 103, "settled at " << n_creep);
  const auto v_creep =
    settling_verdict({creep.begin(), creep.begin() + n_creep}, rule);
  MBSHELL_CHECK(std::abs(v_creep.u - (1. + 0.01 * (103 - 2.5))) < 1e-12 &&
                  std::abs(v_creep.uncertainty - 0.02) < 1e-12,
                v_creep.u << " +- " << v_creep.uncertainty);
  out << "linear creep: settled at " << n_creep << ", u = " << v_creep.u
      << " +- " << v_creep.uncertainty << std::endl;

  std::vector<double> slow;
  for (unsigned int n = 1; n <= 300; ++n)
    slow.push_back(1e-4 * n);
  const unsigned int n_slow        = first_settled(slow, rule);
  SettlingRule       relative_only = rule;
  relative_only.absolute_tolerance = 0.;
  const unsigned int n_relative    = first_settled(slow, relative_only);
  MBSHELL_CHECK(n_slow == 10 && n_relative == 203,
                n_slow << " and " << n_relative);
  out << "slow creep: settled at " << n_slow
      << " with the absolute tolerance, at " << n_relative << " without"
      << std::endl;

  SettlingRule two     = rule;
  two.two_period_means = 2; // the last four periods
  two.minimum_periods  = 2.;
  MBSHELL_CHECK(first_settled(doubled, two) == 4, "k = 2");
  out << "k = 2: settled at " << first_settled(doubled, two) << std::endl;
  return 0;
}
