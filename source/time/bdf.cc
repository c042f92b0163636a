#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/time/bdf.h>

#include <algorithm>
#include <cmath>

namespace mbshell
{
  namespace time
  {
    using namespace dealii;

    std::vector<double>
    lagrange_weights(const std::vector<double> &times,
                     const double               t,
                     const unsigned int         derivative)
    {
      // Derivatives of the Lagrange basis polynomials by the product rule:
      // l_i(t) = prod_{j != i} (t - t_j)/(t_i - t_j). Enumerate which
      // factors are differentiated (at most 2 here).
      const unsigned int  n = times.size();
      std::vector<double> w(n, 0.);
      AssertThrow(derivative <= 2 && derivative < n,
                  ExcMessage("lagrange_weights: derivative order too high"));
      for (unsigned int i = 0; i < n; ++i)
        {
          double denominator = 1.;
          for (unsigned int j = 0; j < n; ++j)
            if (j != i)
              denominator *= times[i] - times[j];
          auto product_without = [&](const unsigned int a,
                                     const unsigned int b) {
            double p = 1.;
            for (unsigned int j = 0; j < n; ++j)
              if (j != i && j != a && j != b)
                p *= t - times[j];
            return p;
          };
          double numerator = 0.;
          if (derivative == 0)
            numerator = product_without(i, i);
          else if (derivative == 1)
            {
              for (unsigned int a = 0; a < n; ++a)
                if (a != i)
                  numerator += product_without(a, a);
            }
          else
            for (unsigned int a = 0; a < n; ++a)
              for (unsigned int b = 0; b < n; ++b)
                if (a != i && b != i && a != b)
                  numerator += product_without(a, b);
          w[i] = numerator / denominator;
        }
      return w;
    }

    void
    TimeHistory::push(const double t, const unsigned int keep)
    {
      times.insert(times.begin(), t);
      if (times.size() > keep)
        times.resize(keep);
    }

    std::vector<double>
    TimeHistory::bdf(const double t, const unsigned int order) const
    {
      std::vector<double> pts{t};
      for (unsigned int i = 0; i < std::min<unsigned int>(order, times.size());
           ++i)
        pts.push_back(times[i]);
      return lagrange_weights(pts, t, 1);
    }

    std::vector<double>
    TimeHistory::predictor(const double t, const unsigned int order) const
    {
      const std::vector<double> pts(times.begin(),
                                    times.begin() +
                                      std::min<unsigned int>(order + 1,
                                                             times.size()));
      return lagrange_weights(pts, t, 0);
    }

    void
    StepControl::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Time stepping");
      prm.add_parameter("Adaptive",
                        adaptive,
                        "Choose the step from the local error estimate; "
                        "otherwise every step is Initial step.",
                        Patterns::Bool());
      prm.add_parameter("Tolerance",
                        tolerance,
                        "Relative local error per step.",
                        Patterns::Double(1e-12, 1.));
      prm.add_parameter("Initial step",
                        initial,
                        "First step (dimensionless time 1/omega).",
                        Patterns::Double(1e-12, 10.));
      prm.add_parameter("Minimum step",
                        minimum,
                        "A run stops with a diagnosis below this step.",
                        Patterns::Double(1e-14, 1.));
      prm.add_parameter("Maximum step",
                        maximum,
                        "Largest step.",
                        Patterns::Double(1e-12, 10.));
      prm.leave_subsection();
    }

    void
    StepControl::check() const
    {
      check_initial_step("Time stepping", minimum, initial, maximum);
    }

    double
    StepControl::next_step(const double dt, const double error) const
    {
      if (!adaptive)
        return dt;
      const double factor =
        error > 0. ? safety * std::cbrt(tolerance / error) : 2.;
      return std::clamp(dt * std::clamp(factor, 0.2, 2.), minimum, maximum);
    }
  } // namespace time
} // namespace mbshell
