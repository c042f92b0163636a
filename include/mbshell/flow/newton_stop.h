#ifndef mbshell_flow_newton_stop_h
#define mbshell_flow_newton_stop_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace mbshell
{
  namespace flow
  {
    /**
     * The stopping test of a linearly contracting iteration (Newton, or the
     * chord iteration with a lagged factorisation), on the max-norm of the
     * updates. An iteration that contracts by rho leaves, after an update
     * delta, an error of at most |delta| rho / (1 - rho) (Hairer & Wanner,
     * Solving ODEs II, IV.8). rho is estimated from the last two updates; the
     * first update, and an update that does not contract, are their own
     * bound. The iteration has converged when the bound is below the
     * tolerance, the update being measured relative to the iterate
     * (relative_update below): an iteration contracting by less than 1/2
     * stops without one more update to confirm it, one contracting more
     * slowly goes on until the error left, not only the update, is small.
     *
     * With @p first_contraction < 1, the contraction measured at the end of
     * the step before, the first update is bounded too, by
     * |delta| (rho0 / (1 - rho0))^0.8 as in RADAU5 (Hairer & Wanner, IV.8:
     * the power makes a small carried rate less trusted; for rho0 > 1/2 the
     * bound of rho0 itself). A step whose
     * predictor is already within the tolerance then takes one iteration.
     */
    class NewtonStop
    {
    public:
      explicit NewtonStop(const double tolerance,
                          const double first_contraction = 1.)
        : tolerance(tolerance)
        , first_contraction(first_contraction)
      {
      }

      /// After an update whose relative_update() is @p update.
      bool
      converged(const double update)
      {
        double bound = update;
        if (previous > 0.)
          {
            rho = update / previous;
            if (rho < 1.)
              bound = update * rho / (1. - rho);
          }
        else if (first_contraction < 1.)
          {
            // Never below the bound of the rate itself (rho0 > 1/2).
            const double f = first_contraction / (1. - first_contraction);
            bound          = update * std::max(f, std::pow(f, 0.8));
          }
        previous = update;
        return bound < tolerance;
      }

      /// The contraction of the last two updates (1 before the second).
      double
      contraction() const
      {
        return rho;
      }

    private:
      const double tolerance;
      const double first_contraction;
      double       previous = 0.; // the update before, 0 before the first
      double       rho      = 1.;
    };

    /**
     * The size of an update of an iterate made of blocks with scales of
     * their own (velocity, pressure, shell positions): the largest over the
     * blocks of |delta_b|_inf / max(1, |x_b|_inf). One norm over all blocks
     * would measure every block against the largest one: at low frequency
     * the dimensionless pressure is about the static pressure (16 000 at
     * 0.1 MHz), and the shell's error would be allowed to be as large.
     */
    inline double
    relative_update(const std::vector<double> &update_norms,
                    const std::vector<double> &iterate_norms)
    {
      double r = 0.;
      for (unsigned int b = 0; b < update_norms.size(); ++b)
        r = std::max(r, update_norms[b] / std::max(1., iterate_norms[b]));
      return r;
    }
  } // namespace flow
} // namespace mbshell

#endif
