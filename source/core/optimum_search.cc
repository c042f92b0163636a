// The search for the maximum over a bracket (core/optimum_search.h,
// doc/sweeps.md).

#include <mbshell/core/optimum_search.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>

namespace mbshell
{
  namespace
  {
    const double golden = 0.5 * (std::sqrt(5.) - 1.); // 0.618...

    /// The point of the largest value in [first, last); of equal ones the
    /// first.
    template <typename Iterator>
    Iterator
    first_largest(const Iterator first, const Iterator last)
    {
      return std::max_element(first, last, [](const auto &a, const auto &b) {
        return a.second < b.second;
      });
    }

    /// A point of values, its value and its neighbours (evaluated points
    /// or the bracket's ends, lower and upper).
    OptimumSearch::Bracket
    around(const std::map<double, double>                &values,
           const std::map<double, double>::const_iterator best,
           const double                                   lower,
           const double                                   upper)
    {
      OptimumSearch::Bracket b;
      b.best  = best->first;
      b.value = best->second;
      b.lower = best == values.begin() ? lower : std::prev(best)->first;
      b.upper =
        std::next(best) == values.end() ? upper : std::next(best)->first;
      return b;
    }
  } // namespace

  OptimumSearch::OptimumSearch(const Settings &s)
    : settings(s)
    , grid(std::pow(10., std::floor(std::log10(0.1 * s.tolerance) + 1e-9)))
  {
    if (!(s.lower < s.upper) || !(s.tolerance > 0.) || s.runs_per_round == 0 ||
        s.maximum_runs < 2)
      throw std::invalid_argument(
        "OptimumSearch: needs lower < upper, a tolerance > 0, at least one "
        "run a round and two runs");
  }

  double
  OptimumSearch::snapped(const double x) const
  {
    // Divided by a power of ten, so that 1.234 is the double read from
    // "1.234" (the runs' folders are named by their frequencies).
    const double per_unit = std::round(1. / grid);
    return std::round(x * per_unit) / per_unit;
  }

  void
  OptimumSearch::add(const double x, const double value)
  {
    values[snapped(x)] =
      std::isnan(value) ? -std::numeric_limits<double>::infinity() : value;
  }

  bool
  OptimumSearch::feasible() const
  {
    return std::any_of(values.begin(), values.end(), [](const auto &v) {
      return std::isfinite(v.second);
    });
  }

  OptimumSearch::Bracket
  OptimumSearch::bracket() const
  {
    if (values.empty())
      {
        Bracket b;
        b.lower = settings.lower;
        b.upper = settings.upper;
        b.best  = 0.5 * (b.lower + b.upper);
        b.value = -std::numeric_limits<double>::infinity();
        return b;
      }
    return around(values,
                  first_largest(values.begin(), values.end()),
                  settings.lower,
                  settings.upper);
  }

  std::vector<OptimumSearch::Bracket>
  OptimumSearch::islands() const
  {
    std::vector<Bracket> found;
    const double         lowest = -std::numeric_limits<double>::infinity();
    for (auto v = values.begin(); v != values.end();)
      {
        if (v->second == lowest)
          {
            ++v;
            continue;
          }
        // The island from v up to the next infeasible point.
        const auto first = v;
        while (v != values.end() && v->second != lowest)
          ++v;
        found.push_back(around(
          values, first_largest(first, v), settings.lower, settings.upper));
      }
    return found;
  }

  bool
  OptimumSearch::resolved(const Bracket &b) const
  {
    // Half a grid step of slack for the rounding of the points.
    return std::max(b.best - b.lower, b.upper - b.best) <=
           settings.tolerance + 0.5 * grid;
  }

  bool
  OptimumSearch::converged() const
  {
    if (!feasible())
      return false;
    if (!settings.every_island)
      return resolved(bracket());
    const auto all = islands();
    return std::all_of(all.begin(), all.end(), [this](const Bracket &b) {
      return resolved(b);
    });
  }

  OptimumSearch::Bracket
  OptimumSearch::target() const
  {
    const Bracket best = bracket();
    if (!settings.every_island || !resolved(best))
      return best;
    std::optional<Bracket> next;
    for (const Bracket &b : islands())
      if (!resolved(b) && (!next || b.value > next->value))
        next = b;
    return next.value_or(best);
  }

  std::string
  OptimumSearch::state() const
  {
    if (values.empty())
      return "searching";
    if (!feasible())
      return "no feasible point";
    if (converged())
      return "converged";
    if (runs() >= settings.maximum_runs)
      return "maximum runs";
    return "searching";
  }

  std::vector<double>
  OptimumSearch::next_round() const
  {
    std::vector<double> points;
    const double        a = settings.lower, w = settings.upper - a;
    const unsigned int  n = settings.runs_per_round;
    if (values.empty())
      {
        if (n == 1)
          points = {a + (1. - golden) * w, a + golden * w};
        else
          for (unsigned int i = 1; i <= n; ++i)
            points.push_back(a + i * w / (n + 1));
      }
    else
      {
        if (state() != "searching")
          return {};
        const Bracket b     = target();
        const double  left  = b.best - b.lower;
        const double  right = b.upper - b.best;
        if (n == 1)
          {
            // The mirror image of the best point lies in its larger side
            // (golden section keeps the ratio of the sides); the golden
            // point of that side when the best point is at the centre.
            double x = b.lower + b.upper - b.best;
            if (std::abs(x - b.best) < 2. * grid)
              x = left > right ? b.best - (1. - golden) * left :
                                 b.best + (1. - golden) * right;
            points.push_back(x);
          }
        else
          {
            // The runs in proportion to the sides longer than the
            // tolerance, each of those at least one.
            const double tol     = settings.tolerance + 0.5 * grid;
            const bool   do_left = left > tol, do_right = right > tol;
            unsigned int n_left =
              !do_left ?
                0 :
              !do_right ?
                n :
                std::clamp<unsigned int>(std::lround(n * left / (left + right)),
                                         1,
                                         n - 1);
            const unsigned int n_right = do_right ? n - n_left : 0;
            for (unsigned int i = 1; i <= n_left; ++i)
              points.push_back(b.lower + i * left / (n_left + 1));
            for (unsigned int i = 1; i <= n_right; ++i)
              points.push_back(b.best + i * right / (n_right + 1));
          }
      }
    // Rounded, new, and within the runs left.
    std::vector<double> round;
    for (const double x : points)
      {
        const double s = snapped(x);
        if (s > settings.lower && s < settings.upper && !values.count(s) &&
            std::find(round.begin(), round.end(), s) == round.end())
          round.push_back(s);
      }
    const std::size_t left_over =
      settings.maximum_runs > runs() ? settings.maximum_runs - runs() : 0;
    if (round.size() > left_over)
      round.resize(left_over);
    return round;
  }

  double
  OptimumSearch::parabolic_estimate() const
  {
    const Bracket b = bracket();
    if (!values.count(b.lower) || !values.count(b.upper))
      return b.best;
    const double x0 = b.lower, x1 = b.best, x2 = b.upper;
    const double y0 = values.at(x0), y1 = b.value, y2 = values.at(x2);
    if (!std::isfinite(y0) || !std::isfinite(y2))
      return b.best;
    // The vertex of the interpolating parabola (divided differences).
    const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
    const double curvature = (d12 - d01) / (x2 - x0);
    if (!(curvature < 0.))
      return b.best;
    return 0.5 * (x0 + x1) - d01 / (2. * curvature);
  }
} // namespace mbshell
