#ifndef mbshell_flow_newton_stop_h
#define mbshell_flow_newton_stop_h

#include <algorithm>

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
     * bound. The iteration has converged when the bound is below tolerance
     * max(1, |x|): an iteration contracting by less than 1/2 stops without
     * one more update to confirm it, one contracting more slowly goes on
     * until the error left, not only the update, is small.
     */
    class NewtonStop
    {
    public:
      explicit NewtonStop(const double tolerance)
        : tolerance(tolerance)
      {
      }

      /// After an update of max-norm @p update to an iterate of max-norm
      /// @p size.
      bool
      converged(const double update, const double size)
      {
        const double rho   = previous > 0. ? update / previous : 1.;
        const double bound = rho < 1. ? update * rho / (1. - rho) : update;
        previous           = update;
        return bound < tolerance * std::max(1., size);
      }

    private:
      const double tolerance;
      double       previous = 0.; // the update before, 0 before the first
    };
  } // namespace flow
} // namespace mbshell

#endif
