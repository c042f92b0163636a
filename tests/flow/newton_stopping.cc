// The Newton stopping test (flow::NewtonStop with flow::relative_update) on
// iterations whose contraction is known: x_{k+1} - x* = rho (x_k - x*) in
// every component, for rho from 0.01 to 0.6, of either sign, from starting
// errors of 1e-2 to 10. The iterate has two blocks with scales of their own,
// as the flow's pressure and shell: the first of size 1e-3 to 1e3, the
// second of size 0.5. When the test reports convergence, the error left in
// each block must be below tolerance max(1, |x_b|_inf); for rho < 1/2 the
// stop must not come later than the plain update test's (every block's
// update below the same bound), which is no bound for rho > 1/2; and for
// rho <= 0.3 it must save an iteration in some of the cases. An iteration
// that does not contract (rho = 1.2) must never stop. A bound without the
// 1 / (1 - rho) factor, a ratio of the wrong updates, or one norm over both
// blocks (the second block's error then reaches tolerance * 1e3) leaves
// errors above the tolerance here.
//
// The same iterations with the contraction carried from a step before
// (NewtonStop's first_contraction = |rho|, as the flow solver carries it):
// the error left must stay below the bound, and for rho <= 0.1 from a
// starting error of twice the tolerance the first update must be enough
// (one iteration, where the test without a carried rate takes two). A first
// bound without the 1 / (1 - rho) factor leaves errors above the tolerance at
// rho = 0.6.

#include <mbshell/flow/newton_stop.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <vector>

#include "../tests.h"

using mbshell::flow::NewtonStop;
using mbshell::flow::relative_update;

namespace
{
  struct Outcome
  {
    bool         converged  = false;
    unsigned int iterations = 0, plain_iterations = 0;
    double       error_ratio = 0.; // error left / (tolerance max(1, |x|))
  };

  Outcome
  iterate(const double rho,
          const double start_error,
          const double size,
          const double tolerance,
          const double first_contraction = 1.)
  {
    // Blocks: {0, 1} of the given size, {2} of size 0.5.
    const std::vector<unsigned int> block{0, 0, 1};
    std::vector<double>             x_star{size, -0.5 * size, 0.5};
    std::vector<double>             x(x_star.size());
    for (unsigned int i = 0; i < x.size(); ++i)
      x[i] = x_star[i] + start_error * (i == 1 ? -1. : 1.) * (1. + 0.3 * i);
    NewtonStop stop(tolerance, first_contraction);
    Outcome    o;
    for (unsigned int k = 0; k < 200; ++k)
      {
        std::vector<double> update(2, 0.), norm(2, 0.), error(2, 0.);
        for (unsigned int i = 0; i < x.size(); ++i)
          {
            const unsigned int b    = block[i];
            const double       next = x_star[i] + rho * (x[i] - x_star[i]);
            update[b] = std::max(update[b], std::abs(next - x[i]));
            x[i]      = next;
            norm[b]   = std::max(norm[b], std::abs(x[i]));
            error[b]  = std::max(error[b], std::abs(x[i] - x_star[i]));
          }
        const double relative = relative_update(update, norm);
        if (o.plain_iterations == 0 && relative < tolerance)
          o.plain_iterations = k + 1;
        if (!o.converged && stop.converged(relative))
          {
            o.converged  = true;
            o.iterations = k + 1;
            for (unsigned int b = 0; b < 2; ++b)
              o.error_ratio =
                std::max(o.error_ratio,
                         error[b] / (tolerance * std::max(1., norm[b])));
          }
        if (o.converged && o.plain_iterations > 0)
          break;
      }
    return o;
  }
} // namespace

int
main()
{
  std::ofstream out         = golden_output(0., 0.);
  const double  tol         = 1e-6;
  double        worst       = 0.;
  bool          never_later = true, always_converged = true;
  unsigned int  saved = 0, cases = 0;
  for (const double rho : {0.01, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6})
    for (const double sign : {1., -1.})
      for (const double start : {1e-2, 1., 10.})
        for (const double size : {1e-3, 1., 1e3})
          {
            const Outcome o = iterate(sign * rho, start, size, tol);
            ++cases;
            always_converged = always_converged && o.converged;
            worst            = std::max(worst, o.error_ratio);
            never_later =
              never_later && (rho > 0.5 || o.iterations <= o.plain_iterations);
            if (rho <= 0.3 && o.iterations < o.plain_iterations)
              ++saved;
          }
  const Outcome diverging = iterate(1.2, 1., 1., tol);

  // The contraction carried from the step before.
  double       carried_worst     = 0.;
  bool         carried_converged = true;
  unsigned int one_iteration = 0, small_starts = 0;
  for (const double rho : {0.01, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6})
    for (const double sign : {1., -1.})
      for (const double start : {2e-6, 1e-2, 1., 10.})
        for (const double size : {1e-3, 1., 1e3})
          {
            const Outcome o   = iterate(sign * rho, start, size, tol, rho);
            carried_converged = carried_converged && o.converged;
            carried_worst     = std::max(carried_worst, o.error_ratio);
            if (start < 1e-5 && rho <= 0.1)
              {
                ++small_starts;
                one_iteration +=
                  o.iterations == 1 &&
                  iterate(sign * rho, start, size, tol).iterations == 2;
              }
          }
  std::cout << "carried contraction: largest error left / bound "
            << carried_worst << "; " << one_iteration << " of " << small_starts
            << " small starts stop after one update" << std::endl;
  std::cout << cases << " cases: largest error left / bound " << worst
            << "; an iteration saved in " << saved << " of them (rho <= 0.3)"
            << std::endl;
  out << "every case converged: " << always_converged << std::endl;
  out << "error left below the tolerance: " << (worst < 1.) << std::endl;
  out << "never later than the update test for rho < 1/2: " << never_later
      << std::endl;
  out << "iterations saved at rho <= 0.3: " << (saved > 0) << std::endl;
  out << "a diverging iteration never stops: " << !diverging.converged
      << std::endl;
  MBSHELL_CHECK(always_converged, "a contracting iteration did not stop");
  MBSHELL_CHECK(worst < 1., "error left above the tolerance: " << worst);
  MBSHELL_CHECK(never_later, "stopped later than the plain update test");
  MBSHELL_CHECK(saved > 0, "no iteration saved");
  MBSHELL_CHECK(!diverging.converged, "a diverging iteration stopped");
  out << "carried contraction: every case converged: " << carried_converged
      << std::endl;
  out << "carried contraction: error left below the tolerance: "
      << (carried_worst < 1.) << std::endl;
  out << "carried contraction: a start near the tolerance takes one update: "
      << (one_iteration == small_starts) << std::endl;
  MBSHELL_CHECK(carried_converged, "a contracting iteration did not stop");
  MBSHELL_CHECK(carried_worst < 1.,
                "error left above the tolerance with the carried contraction: "
                  << carried_worst);
  MBSHELL_CHECK(one_iteration == small_starts,
                "a start near the tolerance did not stop one update earlier");
}
