#ifndef mbshell_statics_continuation_h
#define mbshell_statics_continuation_h

#include <deal.II/lac/vector.h>

#include <mbshell/core/selection.h>
#include <mbshell/statics/static_problem.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace statics
  {
    struct ContinuationSettings
    {
      /// Steps in arclength (through folds) or in eps (stops at a fold).
      enum class Method
      {
        pseudo_arclength,
        natural
      };
      static const SelectionNames<Method> method_names;

      Method         method             = Method::pseudo_arclength;
      double         initial_step       = 0.02;
      double         min_step           = 1e-6;
      double         max_step           = 0.05;
      unsigned int   target_iterations  = 4;
      unsigned int   max_points         = 3000;
      double         location_tolerance = 1e-7;  // in eps
      double         switch_step        = 0.002; // first step off a bifurcation
      double         max_turn_degrees   = 20.;   // tangent turn per step
      NewtonSettings newton;

      /// The Continuation subsection, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Cross-checks after reading (throws BadParameter).
      void
      check() const;
    };

    /// One equilibrium on a branch.
    struct BranchPoint
    {
      dealii::Vector<double> q;
      double                 eps = 0.;
      double                 mu  = 0.;  // constraint multiplier
      dealii::Vector<double> tangent_q; // unit tangent (metric below)
      double                 tangent_eps       = 1.;
      double                 arclength         = 0.;
      unsigned int           newton_iterations = 0;
      std::vector<double>    eigenvalues; // ascending
      unsigned int           n_negative = 0;
    };

    struct CriticalPoint
    {
      std::string            type; // bifurcation | limit
      BranchPoint            point;
      dealii::Vector<double> eigenvector; // critical mode (full space)
      unsigned int           mode = 0;    // dominant Legendre index
    };

    /// Why a branch ended.
    struct Branch
    {
      std::vector<BranchPoint>   points;
      std::vector<CriticalPoint> critical;
      std::string                termination;
      bool                       failed = false;
    };

    /// Whether the step from a to b crosses eps = target. A point exactly
    /// on target belongs to the step that starts there, so it counts once.
    inline bool
    brackets(const BranchPoint &a, const BranchPoint &b, const double target)
    {
      return (a.eps - target) * (b.eps - target) <= 0. && b.eps != target;
    }

    /// Stop conditions of a branch.
    struct BranchLimits
    {
      double eps_min     = -0.5;
      double eps_max     = 2.0;
      double V_ratio_min = 0.5;
    };

    /**
     * Continuation of equilibria in eps, natural or pseudo-arclength, with
     * step-size control (Newton iteration count), stability of every point,
     * and location of the critical points between two points where the
     * number of negative eigenvalues changes: a limit point if eps turns
     * there (the eps component of the tangent changes sign), a bifurcation
     * otherwise. The arclength metric is
     *   ds^2 = dq^T M dq / A0 + deps^2,
     * M the reference Gram matrix, so that the q part is the mean square
     * displacement over the surface.
     */
    class Continuation
    {
    public:
      Continuation(const StaticProblem &problem, const ContinuationSettings &s);

      /// Equilibrium at eps from an initial guess, with its tangent oriented
      /// towards increasing eps, and its stability.
      BranchPoint
      start(const dealii::Vector<double> &guess, const double eps) const;

      /// Follow a branch from a point until a limit is met.
      Branch
      follow(
        const BranchPoint                              &first,
        const BranchLimits                             &limits,
        const std::function<void(const BranchPoint &)> &on_point =
          [](const BranchPoint &) {}) const;

      /**
       * Leave a bifurcation point along its critical eigenvector, trying both
       * signs; the branch whose first point has the lower eps (the
       * subcritical side, which leads to the limit point) is returned as the
       * first point of the new branch.
       */
      BranchPoint
      switch_branch(const CriticalPoint &c) const;

      /**
       * The point at eps = target between a and b (a consecutive pair of the
       * same branch, with target between their eps), located in arclength.
       */
      BranchPoint
      point_at_eps(const BranchPoint &a,
                   const double       target,
                   const double       ds) const;

      double
      V_ratio(const BranchPoint &p) const;

      /// The step that led from a to its successor b on a branch.
      double
      step_between(const BranchPoint &a, const BranchPoint &b) const
      {
        return settings.method == ContinuationSettings::Method::natural ?
                 std::abs(b.eps - a.eps) :
                 b.arclength - a.arclength;
      }

      /// Legendre index of the largest normal component of a mode.
      unsigned int
      mode_of(const BranchPoint &p, const dealii::Vector<double> &v) const;

      double
      metric_dot(const dealii::Vector<double> &a_q,
                 const double                  a_eps,
                 const dealii::Vector<double> &b_q,
                 const double                  b_eps) const;

      /// Angle between the unit tangents of p and r, in degrees.
      double
      turn_degrees(const BranchPoint &p, const BranchPoint &r) const;

      /// Distance of x from the chord p -> r of a step, in the metric.
      double
      distance_to_step(const BranchPoint &x,
                       const BranchPoint &p,
                       const BranchPoint &r) const;

    private:
      /**
       * Corrector from p along its tangent with step ds; false if Newton
       * fails or (if check_distance) the corrector travels further than ds
       * from the predictor. The result carries its tangent (oriented along
       * p's) and its stability.
       */
      bool
      step(const BranchPoint &p,
           const double       ds,
           BranchPoint       &result,
           const bool         check_distance = true) const;

      /// Tangent and stability of a converged point, from the Jacobian and
      /// R_eps given (the corrector's last ones) or evaluated at p.
      void
      finish_point(
        BranchPoint                      &p,
        const dealii::Vector<double>     &prev_tq,
        const double                      prev_te,
        const dealii::FullMatrix<double> *corrector_J     = nullptr,
        const dealii::Vector<double>     *corrector_R_eps = nullptr) const;

      /// Root of g(s) on (0, ds) for corrector steps from p (Illinois).
      BranchPoint
      locate(const BranchPoint                                &p,
             const double                                      ds,
             const std::function<double(const BranchPoint &)> &g,
             double                                            g0,
             double                                            g1) const;

      const StaticProblem       &problem;
      const ContinuationSettings settings;
      dealii::FullMatrix<double> metric; // M / A0
    };
  } // namespace statics
} // namespace mbshell

#endif
