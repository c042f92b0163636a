#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/time/bdf.h>

#include <algorithm>
#include <cmath>

namespace mbshell
{
  namespace time
  {
    using namespace dealii;

    double
    bdf_amplification(const unsigned int order, const std::complex<double> z)
    {
      // Fixed steps: sum_i a_i y_{n+1-i} = z y_{n+1}, a the BDF weights of
      // equal steps, so y_{n+1} = sum_{j>=1} c_j y_{n+1-j} with
      // c_j = -a_j / (a_0 - z). The amplification is the spectral radius of
      // that recurrence's companion matrix C, taken as the real matrix
      // [[Re C, -Im C], [Im C, Re C]], whose eigenvalues are those of C and
      // of its conjugate (the same moduli).
      std::vector<double> times(order + 1);
      for (unsigned int i = 0; i <= order; ++i)
        times[i] = -double(i);
      const std::vector<double> a = lagrange_weights(times, 0., 1);
      const unsigned int        k = order;
      LAPACKFullMatrix<double>  M(2 * k, 2 * k);
      for (unsigned int j = 0; j < k; ++j)
        {
          const std::complex<double> c = -a[j + 1] / (a[0] - z);
          M(0, j)                      = c.real();
          M(0, k + j)                  = -c.imag();
          M(k, j)                      = c.imag();
          M(k, k + j)                  = c.real();
        }
      for (unsigned int i = 1; i < k; ++i)
        {
          M(i, i - 1)         = 1.;
          M(k + i, k + i - 1) = 1.;
        }
      M.compute_eigenvalues();
      double largest = 0.;
      for (unsigned int i = 0; i < 2 * k; ++i)
        largest = std::max(largest, std::abs(M.eigenvalue(i)));
      return largest;
    }

    double
    damping_step_limit(const unsigned int         order,
                       const std::complex<double> lambda,
                       const double               dt_max)
    {
      AssertThrow(lambda.real() < 0.,
                  ExcMessage("damping_step_limit: the mode must decay"));
      // From a step that resolves the mode by far, up in 0.5 % increments.
      double dt = std::min(dt_max, 1e-3 / std::abs(lambda));
      while (dt < dt_max)
        {
          const double next = std::min(dt_max, 1.005 * dt);
          if (bdf_amplification(order, lambda * next) >
              std::exp(0.5 * lambda.real() * next))
            return dt;
          dt = next;
        }
      return dt_max;
    }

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
      add_parameter(prm,
                    "Adaptive",
                    adaptive,
                    "Choose the step from the local error estimate; "
                    "otherwise every step is Initial step.",
                    Patterns::Bool());
      add_parameter(prm,
                    "Tolerance",
                    tolerance,
                    "Relative local error per step.",
                    Patterns::Double(1e-12, 1.));
      add_parameter(prm,
                    "Initial step",
                    initial,
                    "First step (dimensionless time 1/omega).",
                    Patterns::Double(1e-12, 10.));
      add_parameter(prm,
                    "Minimum step",
                    minimum,
                    "A run stops with a diagnosis below this step.",
                    Patterns::Double(1e-14, 1.));
      add_parameter(prm,
                    "Maximum step",
                    maximum,
                    "Largest step.",
                    Patterns::Double(1e-12, 10.));
      add_parameter(prm,
                    "BDF order",
                    order,
                    "Order of the variable-step BDF method (the first "
                    "steps ramp up from BDF1). 2 is A-stable; 3 is "
                    "A(86 deg)-stable and much more "
                    "accurate per step (doc/benchmarks.md).",
                    Patterns::Integer(1, 3));
      add_parameter(prm,
                    "Breathing mode limit",
                    breathing_mode_limit,
                    "true: the steps (Maximum step, and Initial step with "
                    "fixed steps) are cut to the largest with which the BDF "
                    "method damps the bubble's breathing mode at least at "
                    "half its rate (time::damping_step_limit, the mode of "
                    "the reduced spherical model); without it BDF3 at long "
                    "steps makes the mode grow, as at low drive frequencies "
                    "(doc/sweeps.md). The run says when it cuts.");
      add_parameter(prm,
                    "Startup halvings",
                    startup_halvings,
                    "m: the run starts with the steps dt/2^m, dt/2^m, "
                    "dt/2^(m-1), ..., dt/2 (together one step dt = "
                    "Initial step), which resolves the low-order first "
                    "steps and the impulsive start of the forcing; 0: "
                    "no ramp. Fixed steps only (adaptive runs start "
                    "at Initial step).",
                    Patterns::Integer(0, 10));
      prm.leave_subsection();
    }

    void
    StepControl::check() const
    {
      check_initial_step("Time stepping", minimum, initial, maximum);
      // Steps are in units of 1/omega: a forcing period is 2 pi.
      const double period = 2. * 3.14159265358979323846;
      if (maximum > period || (!adaptive && initial > period))
        throw BadParameter(adaptive ? "Time stepping/Maximum step" :
                                      "Time stepping/Initial step",
                           format(adaptive ? maximum : initial),
                           "at most one forcing period, 2 pi = 6.283185307 "
                           "(the steps are in units of 1/omega)");
    }

    double
    StepControl::local_error(const double       corrector_minus_predictor,
                             const unsigned int order)
    {
      double harmonic = 0.;
      for (unsigned int j = 1; j <= order; ++j)
        harmonic += 1. / j;
      const double C = 1. / ((order + 1) * harmonic);
      return C / (1. + C) * corrector_minus_predictor;
    }

    double
    StepControl::step_factor(const double error, const unsigned int order) const
    {
      const double factor =
        error > 0. ? safety * std::pow(tolerance / error, 1. / (order + 1)) :
                     2.;
      return std::clamp(factor, 0.2, 2.);
    }

    double
    StepControl::next_step(const double       dt,
                           const double       error,
                           const unsigned int order) const
    {
      if (!adaptive)
        return dt;
      return std::clamp(dt * step_factor(error, order), minimum, maximum);
    }

    double
    StepControl::startup_factor(const unsigned int step) const
    {
      if (step >= startup_halvings + 1)
        return 1.;
      // steps 0 and 1 at 2^-m, step s >= 1 at 2^(s-1-m)
      const int exponent = (step == 0 ? -int(startup_halvings) :
                                        int(step) - 1 - int(startup_halvings));
      return std::ldexp(1., exponent);
    }
  } // namespace time
} // namespace mbshell
