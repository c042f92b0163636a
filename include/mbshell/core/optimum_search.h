#ifndef mbshell_core_optimum_search_h
#define mbshell_core_optimum_search_h

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace mbshell
{
  /**
   * The search for the maximum of an objective over a bracket [lower,
   * upper] by rounds of runs (doc/sweeps.md, "Finding the optimum"). The
   * evaluated point of the largest value and its evaluated neighbours (or
   * the bracket's ends) bound the maximum of a unimodal objective; each
   * round places its runs in the two sides of that best point:
   * * one run a round: golden section (the seed is the two golden points,
   *   then the point mirrored about the best one, in its larger side);
   * * n >= 2 runs a round: the seed is n evenly spaced points, then the
   *   runs split the sides longer than the tolerance into equal parts,
   *   shared in proportion to their lengths (two runs halve the bracket).
   * The search has converged when both sides of the best point are within
   * the tolerance, so that the maximum of a unimodal objective is within
   * the tolerance of the best point. An infeasible point (a failed run)
   * has the value -infinity, so the search closes in on the edge of the
   * feasible part where the objective rises up to it. Points are rounded
   * to a tenth of the tolerance, rounded down to a power of ten. The
   * points depend only on the values returned, not on who computed them.
   *
   * Infeasible points can cut the feasible ones into islands (runs of
   * consecutive feasible points), each with a maximum of its own. With
   * every_island, a search that has converged on the island of its best
   * point goes on to the other islands, the best first, until each is
   * bounded to the tolerance; on one island it makes the same runs as
   * without.
   */
  class OptimumSearch
  {
  public:
    struct Settings
    {
      double       lower = 0., upper = 1.;
      double       tolerance      = 0.02;
      unsigned int runs_per_round = 2;
      unsigned int maximum_runs   = 30;
      /// Bound the maximum of every island, not only of the best one.
      bool every_island = false;
    };

    explicit OptimumSearch(const Settings &settings);

    /// The points of the next round; empty once the search has ended.
    std::vector<double>
    next_round() const;
    /// The value at a point of a round (-infinity: infeasible).
    void
    add(const double x, const double value);

    /// The best point, the value there, and its neighbours (the bracket
    /// about it; the search's bracket before any point).
    struct Bracket
    {
      double lower = 0., best = 0., upper = 0., value = 0.;
    };
    Bracket
    bracket() const;
    /// The islands of feasible points in the order of x, each as its
    /// best point, the value there and its neighbours (evaluated points
    /// or the bracket's ends).
    std::vector<Bracket>
    islands() const;
    /// The vertex of the parabola through the best point and its two
    /// evaluated, feasible neighbours (the best point when it has not two
    /// or the parabola does not open downwards).
    double
    parabolic_estimate() const;
    /// "searching", "converged", "maximum runs" or "no feasible point".
    std::string
    state() const;
    std::size_t
    runs() const
    {
      return values.size();
    }
    /// The rounding of the points.
    double
    resolution() const
    {
      return grid;
    }

  private:
    const Settings           settings;
    double                   grid;
    std::map<double, double> values;
    bool
    converged() const;
    /// Whether both sides of a bracket's best point are within the
    /// tolerance.
    bool
    resolved(const Bracket &b) const;
    /// The bracket the next round refines: the best point's, or with
    /// every_island once that is resolved, the best unresolved island's.
    Bracket
    target() const;
    bool
    feasible() const;
    double
    snapped(const double x) const;
  };
} // namespace mbshell

#endif
