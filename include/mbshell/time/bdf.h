#ifndef mbshell_time_bdf_h
#define mbshell_time_bdf_h

#include <complex>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace time
  {
    /**
     * Weights w_i such that sum_i w_i y(times[i]) is the derivative of the
     * given order at t of the polynomial through the points (times[i], y_i).
     * BDF-k coefficients (derivative 1 at times[0] through k+1 points),
     * extrapolation predictors (order 0) and second differences (order 2)
     * for unequal steps all come from this one formula.
     */
    std::vector<double>
    lagrange_weights(const std::vector<double> &times,
                     const double               t,
                     const unsigned int         derivative);

    /// The step history t_{n+1}, t_n, t_{n-1}, ... (newest first).
    class TimeHistory
    {
    public:
      explicit TimeHistory(const double t0)
        : times{t0}
      {
      }
      /// The levels of a checkpoint, newest first.
      explicit TimeHistory(const std::vector<double> &levels)
        : times(levels)
      {
      }

      /// The time of the newest accepted level.
      double
      current() const
      {
        return times.front();
      }
      unsigned int
      n_levels() const
      {
        return times.size();
      }
      /// Accept a new level at t (keeps the newest `keep` levels).
      void
      push(const double t, const unsigned int keep = 4);

      /// BDF coefficients of order min(order, available) for a step to t,
      /// applying to y(t), y_n, y_{n-1}, ...: dy/dt(t) = sum a_i y_i.
      std::vector<double>
      bdf(const double t, const unsigned int order) const;

      /// Extrapolation weights for y(t) from y_n, y_{n-1}, ... (order + 1
      /// levels, fewer if not available).
      std::vector<double>
      predictor(const double t, const unsigned int order) const;

      /// The levels as a vector, newest first.
      const std::vector<double> &
      levels() const
      {
        return times;
      }

    private:
      std::vector<double> times;
    };

    /**
     * The amplification of the mode y' = lambda y by one fixed step of
     * BDF-order at z = lambda dt: the largest modulus of the roots of the
     * method's characteristic polynomial. Above 1 the step makes the mode
     * grow; BDF3 is not A-stable, and does so for lightly damped modes
     * close to the imaginary axis.
     */
    double
    bdf_amplification(const unsigned int order, const std::complex<double> z);

    /**
     * The largest step up to dt_max with which fixed-step BDF-order damps
     * the decaying mode y' = lambda y at least at half its own rate,
     * bdf_amplification(order, lambda dt') <= exp(Re(lambda) dt' / 2) for
     * every dt' up to it (searched in increments of 0.5 %): a step beyond
     * it lets the mode decay too slowly or grow.
     */
    double
    damping_step_limit(const unsigned int         order,
                       const std::complex<double> lambda,
                       const double               dt_max);

    /**
     * Step-size control for variable-step BDF of order k (1-3) from the
     * difference between the corrector and an extrapolation predictor
     * through k+1 levels (Milne's device: with the BDF-k error constant
     * C_k = 1/((k+1) sum_{j<=k} 1/j), the local error is
     * C_k/(1 + C_k) times the difference; 2/11 for BDF2).
     */
    struct StepControl
    {
      bool         adaptive       = true;
      double       tolerance      = 1e-4; // local error, relative
      double       initial        = 1e-3; // first step
      double       minimum        = 1e-8;
      double       maximum        = 0.1;
      double       safety         = 0.9;
      unsigned int max_rejections = 20; // in a row
      unsigned int order          = 2;  // BDF order
      /// The run starts with steps initial/2^m, initial/2^m,
      /// initial/2^(m-1), ..., initial/2 (which add up to one step), so
      /// that the low-order start-up steps and the impulsive start of the
      /// forcing are resolved; 0: no ramp.
      unsigned int startup_halvings = 0;
      /// Limit the steps so that BDF damps the bubble's breathing mode
      /// (DynamicRun applies it with damping_step_limit).
      bool breathing_mode_limit = true;

      /// The Time stepping subsection, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Cross-checks after reading (throws BadParameter).
      void
      check() const;

      /// Local error estimate of BDF-order from the corrector-predictor
      /// difference.
      static double
      local_error(const double       corrector_minus_predictor,
                  const unsigned int order);

      /// The factor safety (tolerance/error)^(1/(order+1)) on the step
      /// (the error of BDF-order scales as dt^(order+1)), within [0.2, 2].
      double
      step_factor(const double error, const unsigned int order) const;

      /// Next step after a step dt with the given error estimate.
      double
      next_step(const double       dt,
                const double       error,
                const unsigned int order) const;

      /// The step-size factor of the start-up ramp for the given step index
      /// (1 from step startup_halvings + 1 on).
      double
      startup_factor(const unsigned int step) const;
    };
  } // namespace time
} // namespace mbshell

#endif
