// The search for the optimum (core/optimum_search.h) on objectives with a
// known maximum, over the bracket [0.8, 2.4] with the tolerance 0.02:
// * a parabola with its vertex at 1.234: the best point is within the
//   tolerance and the parabola through it and its neighbours has its
//   vertex there, to the rounding of the points (1e-3);
// * a narrow resonance peak at 1.75 (a Lorentzian of half width 0.05);
// * a rise up to a cliff at 1.5 (infeasible above): the best point lies
//   within the tolerance below the cliff;
// * a monotone rise: the best point within the tolerance of the upper end;
// * no feasible point: the search ends after its seed;
// * two islands of feasible points: a slow rise to a cliff at 1.4 below
//   an infeasible band [1.4, 1.7) and a faster hump at 1.95 above it
//   (infeasible from 2.2), the cliff's edge the highest: the seed lands
//   on the hump, and the search of the best island converges there
//   (within the tolerance of 1.95); with every island it goes on to the
//   cliff and ends within the tolerance below 1.4 (two runs a round; the
//   golden seed lands in the band and on the hump, no run of it below
//   the band, so that island is never seen and both searches end on the
//   hump). On the objectives of one island every island makes the same
//   runs as the best island.
// The number of runs is bounded by hand: with two runs a round the seed's
// sides are W/3 and every round halves them, so ceil(log2(W/(3 tol))) = 5
// rounds after the seed, 12 runs; golden section (one run a round) leaves
// sides of at most 0.382 W 0.618^(n-2) after n runs, within the tolerance
// for n = 10 (plus one for the rounding of the points). A grid of spacing
// 2 tol over the bracket needs 39 runs.

#include <mbshell/core/optimum_search.h>

#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "../tests.h"

using namespace mbshell;

namespace
{
  struct Outcome
  {
    OptimumSearch::Bracket bracket;
    double                 estimate = 0.;
    std::size_t            runs = 0, rounds = 0, islands = 0;
    std::string            state;
  };

  Outcome
  search(const std::function<double(double)> &objective,
         const unsigned int                   runs_per_round,
         const bool                           every_island = false)
  {
    OptimumSearch::Settings s;
    s.lower          = 0.8;
    s.upper          = 2.4;
    s.tolerance      = 0.02;
    s.runs_per_round = runs_per_round;
    s.maximum_runs   = 40;
    s.every_island   = every_island;
    OptimumSearch search(s);
    Outcome       o;
    for (auto round = search.next_round(); !round.empty();
         round      = search.next_round())
      {
             // In reverse order: the points must not depend on it.
        for (auto x = round.rbegin(); x != round.rend(); ++x)
          search.add(*x, objective(*x));
        ++o.rounds;
      }
    o.bracket  = search.bracket();
    o.estimate = search.parabolic_estimate();
    o.runs     = search.runs();
    o.state    = search.state();
    o.islands  = search.islands().size();
    return o;
  }

  void
  report(std::ostream      &out,
         const std::string &name,
         const Outcome     &o,
         const double       x_max)
  {
    out << name << ": " << o.state << " after " << o.runs << " runs in "
        << o.rounds << " rounds, best " << o.bracket.best << " in ["
        << o.bracket.lower << ", " << o.bracket.upper << "], |best - " << x_max
        << "| = " << std::abs(o.bracket.best - x_max) << ", parabola "
        << o.estimate << ", " << o.islands << " island(s)" << std::endl;
  }
} // namespace

int
main()
{
  auto         out = golden_output(1e-9, 1e-12);
  const double tol = 0.02, inf = std::numeric_limits<double>::infinity();

  const auto parabola = [](double x) { return -(x - 1.234) * (x - 1.234); };
  const auto peak     = [](double x) {
    return 1. / ((x - 1.75) * (x - 1.75) + 0.05 * 0.05);
  };
  const auto cliff   = [inf](double x) { return x <= 1.5 ? x : -inf; };
  const auto rise    = [](double x) { return x; };
  const auto islands = [inf](double x) {
    return x < 1.4             ? 6. * std::exp(-(1.4 - x) / 0.03) :
           x < 1.7 || x >= 2.2 ? -inf :
                                 3. - 10. * (x - 1.95) * (x - 1.95);
  };

  for (const unsigned int n : {2u, 1u})
    {
      const std::string tag      = n == 2 ? " (2 a round)" : " (golden)";
      const std::size_t max_runs = n == 2 ? 12 : 11;
      const Outcome     p        = search(parabola, n);
      const Outcome     l        = search(peak, n);
      const Outcome     c        = search(cliff, n);
      const Outcome     r        = search(rise, n);

      for (const Outcome *o : {&p, &l})
        MBSHELL_CHECK(o->state == "converged" && o->runs <= max_runs,
                      o->state << " after " << o->runs << " runs" << tag);
      MBSHELL_CHECK(std::abs(p.bracket.best - 1.234) <= tol,
                    p.bracket.best << tag);
      MBSHELL_CHECK(std::abs(p.estimate - 1.234) <= 1e-3, p.estimate << tag);
      MBSHELL_CHECK(std::abs(l.bracket.best - 1.75) <= tol,
                    l.bracket.best << tag);
      MBSHELL_CHECK(c.state == "converged" && c.bracket.best <= 1.5 &&
                      1.5 - c.bracket.best <= tol,
                    c.bracket.best << tag);
      MBSHELL_CHECK(r.state == "converged" && 2.4 - r.bracket.best <= tol &&
                      r.bracket.upper == 2.4,
                    r.bracket.best << tag);
      report(out, "parabola" + tag, p, 1.234);
      report(out, "peak" + tag, l, 1.75);
      report(out, "cliff" + tag, c, 1.5);
      report(out, "rise" + tag, r, 2.4);

      // One island: every island makes the same runs.
      for (const auto &[objective, o] :
           std::vector<std::pair<std::function<double(double)>, Outcome>>{
             {parabola, p}, {peak, l}, {cliff, c}, {rise, r}})
        {
          const Outcome e = search(objective, n, true);
          MBSHELL_CHECK(e.runs == o.runs && e.bracket.best == o.bracket.best &&
                          e.islands == 1,
                        e.runs << " runs, best " << e.bracket.best << tag);
        }

      // Two islands.
      const Outcome best_island = search(islands, n);
      const Outcome every       = search(islands, n, true);
      MBSHELL_CHECK(best_island.state == "converged" &&
                      std::abs(best_island.bracket.best - 1.95) <= tol,
                    best_island.bracket.best << tag);
      if (n == 2)
        MBSHELL_CHECK(every.state == "converged" && every.islands == 2 &&
                        every.bracket.best < 1.4 &&
                        1.4 - every.bracket.best <= tol,
                      every.state << " " << every.bracket.best << " "
                                  << every.islands << tag);
      else
        MBSHELL_CHECK(every.runs == best_island.runs &&
                        every.bracket.best == best_island.bracket.best,
                      every.bracket.best << tag);
      report(out, "two islands, the best" + tag, best_island, 1.95);
      report(out, "two islands, every" + tag, every, 1.4);

      OptimumSearch::Settings s;
      s.lower = 0.8, s.upper = 2.4, s.runs_per_round = n;
      OptimumSearch failed(s);
      for (const double x : failed.next_round())
        failed.add(x, -inf);
      MBSHELL_CHECK(failed.state() == "no feasible point" &&
                      failed.next_round().empty(),
                    failed.state() << tag);
      out << "nothing feasible" << tag << ": " << failed.state() << " after "
          << failed.runs() << " runs" << std::endl;
    }

  // The maximum number of runs ends a search that has not converged.
  OptimumSearch::Settings s;
  s.lower = 0.8, s.upper = 2.4, s.maximum_runs = 5;
  OptimumSearch short_search(s);
  for (auto round = short_search.next_round(); !round.empty();
       round      = short_search.next_round())
    for (const double x : round)
      short_search.add(x, parabola(x));
  MBSHELL_CHECK(short_search.runs() == 5 &&
                  short_search.state() == "maximum runs",
                short_search.runs() << " " << short_search.state());
  out << "five runs at most: " << short_search.state() << " after "
      << short_search.runs() << " runs" << std::endl;
  return 0;
}
