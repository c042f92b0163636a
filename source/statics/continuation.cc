#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/shell/self_contact.h>
#include <mbshell/shell/shape_modes.h>
#include <mbshell/statics/continuation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mbshell
{
  namespace statics
  {
    using namespace dealii;

    const SelectionNames<ContinuationSettings::Method>
      ContinuationSettings::method_names = {{Method::pseudo_arclength,
                                             "pseudo-arclength"},
                                            {Method::natural, "natural"}};

    void
    ContinuationSettings::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Continuation");
      add_selection(prm,
                    "Method",
                    method,
                    method_names,
                    "Natural continuation in eps cannot pass limit points.");
      add_parameter(prm,
                    "Initial step",
                    initial_step,
                    "First step (arclength, or eps for natural).",
                    Patterns::Double(1e-8, 1.));
      add_parameter(prm,
                    "Minimum step",
                    min_step,
                    "A branch stops with a diagnosis below this step.",
                    Patterns::Double(1e-12, 1.));
      add_parameter(prm,
                    "Maximum step",
                    max_step,
                    "Largest step.",
                    Patterns::Double(1e-8, 1.));
      add_parameter(prm,
                    "Target Newton iterations",
                    target_iterations,
                    "The step grows or shrinks to meet this count.",
                    Patterns::Integer(1, 20));
      add_parameter(prm,
                    "Maximum points per branch",
                    max_points,
                    "Safety bound.",
                    Patterns::Integer(2, 100000));
      add_parameter(prm,
                    "Location tolerance",
                    location_tolerance,
                    "Critical points are located to this accuracy in eps.",
                    Patterns::Double(1e-12, 1e-3));
      add_parameter(prm,
                    "Branch switching step",
                    switch_step,
                    "Size of the first step off a bifurcation point.",
                    Patterns::Double(1e-6, 0.5));
      add_parameter(prm,
                    "Maximum turning angle (degrees)",
                    max_turn_degrees,
                    "A step whose tangent turns further (in the metric) "
                    "is halved: a sharp fold is not cut across.",
                    Patterns::Double(1., 90.));
      add_parameter(prm,
                    "Newton tolerance",
                    newton.tolerance,
                    "Max-norm of the Newton update.",
                    Patterns::Double(1e-15, 1e-4));
      add_parameter(prm,
                    "Maximum Newton iterations",
                    newton.max_iterations,
                    "Per corrector.",
                    Patterns::Integer(1, 100));
      prm.leave_subsection();
    }

    void
    ContinuationSettings::check() const
    {
      check_initial_step("Continuation", min_step, initial_step, max_step);
      if (target_iterations > newton.max_iterations)
        throw BadParameter("Continuation/Target Newton iterations",
                           std::to_string(target_iterations),
                           "at most Maximum Newton iterations (" +
                             std::to_string(newton.max_iterations) + ")");
    }

    Continuation::Continuation(const StaticProblem        &problem,
                               const ContinuationSettings &s)
      : problem(problem)
      , settings(s)
      , metric(problem.gram())
    {
      metric /= problem.model().reference_area();
    }

    double
    Continuation::metric_dot(const Vector<double> &a_q,
                             const double          a_eps,
                             const Vector<double> &b_q,
                             const double          b_eps) const
    {
      return metric.matrix_scalar_product(a_q, b_q) + a_eps * b_eps;
    }

    double
    Continuation::V_ratio(const BranchPoint &p) const
    {
      return problem.model().volume(p.q) / problem.V0();
    }

    unsigned int
    Continuation::mode_of(const BranchPoint &p, const Vector<double> &v) const
    {
      return shell::dominant_mode(
        shell::normal_displacement_modes(problem.model(), p.q, v, 10));
    }

    void
    Continuation::finish_point(BranchPoint              &p,
                               const Vector<double>     &prev_tq,
                               const double              prev_te,
                               const FullMatrix<double> *corrector_J,
                               const Vector<double>     *corrector_R_eps) const
    {
      const unsigned int n = problem.n_dofs();
      Vector<double>     R, R_eps;
      FullMatrix<double> J;
      if (corrector_J)
        {
          J     = *corrector_J;
          R_eps = *corrector_R_eps;
        }
      else
        problem.residual(p.q, p.eps, R, &J, &R_eps);
      // Tangent: [J l R_eps; l^T 0 0; (M t_prev)^T 0 te_prev] t = e_last.
      Vector<double> Mt(n), rhs(n + 2);
      metric.vmult(Mt, prev_tq);
      LAPACKFullMatrix<double> A =
        problem.bordered_jacobian(J, &R_eps, &Mt, prev_te);
      rhs[n + 1] = 1.;
      A.compute_lu_factorization();
      A.solve(rhs);
      p.tangent_q.reinit(n);
      for (unsigned int i = 0; i < n; ++i)
        p.tangent_q[i] = rhs[i];
      p.tangent_eps     = rhs[n + 1];
      const double norm = std::sqrt(
        metric_dot(p.tangent_q, p.tangent_eps, p.tangent_q, p.tangent_eps));
      p.tangent_q /= norm;
      p.tangent_eps /= norm;
      const Stability s = problem.stability(J, false);
      p.eigenvalues     = s.eigenvalues;
      p.n_negative      = s.n_negative;
    }

    double
    Continuation::turn_degrees(const BranchPoint &p, const BranchPoint &r) const
    {
      // Both tangents have unit length in the metric.
      const double c =
        metric_dot(p.tangent_q, p.tangent_eps, r.tangent_q, r.tangent_eps);
      return std::acos(std::clamp(c, -1., 1.)) * 180. / numbers::PI;
    }

    double
    Continuation::distance_to_step(const BranchPoint &x,
                                   const BranchPoint &p,
                                   const BranchPoint &r) const
    {
      // The closest point p + t (r - p), t in [0, 1], of the chord: a loop
      // that passes its first point between two steps is still seen.
      Vector<double> a_q(x.q), d_q(r.q);
      a_q -= p.q;
      d_q -= p.q;
      const double a_eps = x.eps - p.eps, d_eps = r.eps - p.eps;
      const double dd = metric_dot(d_q, d_eps, d_q, d_eps);
      const double t =
        (dd > 0. ? std::clamp(metric_dot(a_q, a_eps, d_q, d_eps) / dd, 0., 1.) :
                   0.);
      a_q.add(-t, d_q);
      const double e = a_eps - t * d_eps;
      return std::sqrt(metric_dot(a_q, e, a_q, e));
    }

    BranchPoint
    Continuation::start(const Vector<double> &guess, const double eps) const
    {
      BranchPoint p;
      p.q           = guess;
      p.eps         = eps;
      const int its = problem.solve(p.q, eps, settings.newton);
      if (its < 0)
        throw SolverFailure("Newton did not converge for the starting point "
                            "at eps = " +
                            format(eps));
      p.newton_iterations = its;
      finish_point(p, Vector<double>(problem.n_dofs()), 1.);
      return p;
    }

    bool
    Continuation::step(const BranchPoint &p,
                       const double       ds,
                       BranchPoint       &r,
                       const bool         check_distance) const
    {
      const unsigned int n = problem.n_dofs();
      r                    = p;
      if (settings.method == ContinuationSettings::Method::natural)
        {
          const double deps = (p.tangent_eps >= 0 ? ds : -ds);
          r.q.add(deps / p.tangent_eps, p.tangent_q);
          r.eps         = p.eps + deps;
          const int its = problem.solve(r.q, r.eps, settings.newton);
          if (its < 0)
            return false;
          r.newton_iterations = its;
          Vector<double> dq(r.q);
          dq -= p.q;
          r.arclength = p.arclength + std::sqrt(metric_dot(dq, deps, dq, deps));
          finish_point(r, p.tangent_q, p.tangent_eps);
          return true;
        }

      // Pseudo-arclength corrector on (q, mu, eps).
      r.q.add(ds, p.tangent_q);
      r.eps += ds * p.tangent_eps;
      Vector<double> Mt(n);
      metric.vmult(Mt, p.tangent_q);
      const Vector<double> &ell = problem.constraint();
      Vector<double>        R, R_eps, rhs(n + 2);
      FullMatrix<double>    J;
      double                previous_update = -1.;
      for (unsigned int it = 0; it <= settings.newton.max_iterations; ++it)
        {
          problem.residual(r.q, r.eps, R, &J, &R_eps);
          Vector<double> dq(r.q);
          dq -= p.q;
          for (unsigned int i = 0; i < n; ++i)
            rhs[i] = -(R[i] + r.mu * ell[i]);
          rhs[n]     = -(ell * r.q - problem.constraint_value());
          rhs[n + 1] = -((Mt * dq) + p.tangent_eps * (r.eps - p.eps) - ds);
          const double res = rhs.linfty_norm();
          if (!std::isfinite(res))
            return false;
          LAPACKFullMatrix<double> A =
            problem.bordered_jacobian(J, &R_eps, &Mt, p.tangent_eps);
          A.compute_lu_factorization();
          A.solve(rhs);
          problem.scale_to_admissible(r.q, rhs);
          for (unsigned int i = 0; i < n; ++i)
            r.q[i] += rhs[i];
          r.mu += rhs[n];
          r.eps += rhs[n + 1];
          const double update = rhs.linfty_norm();
          if (settings.newton.converged(update, previous_update, res))
            {
              // A corrector that travels further than the step itself has
              // jumped to another part of the solution set: reject.
              Vector<double> dq_pred(r.q);
              dq_pred -= p.q;
              dq_pred.add(-ds, p.tangent_q);
              const double deps_pred = r.eps - p.eps - ds * p.tangent_eps;
              if (check_distance &&
                  std::sqrt(
                    metric_dot(dq_pred, deps_pred, dq_pred, deps_pred)) > ds)
                return false;
              r.newton_iterations = it + 1;
              r.arclength         = p.arclength + ds;
              // The corrector's last Jacobian is that of r up to the last
              // update (small: the iterate has converged): no second
              // evaluation.
              finish_point(r, p.tangent_q, p.tangent_eps, &J, &R_eps);
              return true;
            }
          previous_update = update;
        }
      return false;
    }

    BranchPoint
    Continuation::locate(const BranchPoint                                &p,
                         const double                                      ds,
                         const std::function<double(const BranchPoint &)> &g,
                         double                                            ga,
                         double gb) const
    {
      // The bracket [a, b] in step length from p. Each trial corrector starts
      // from the bracket end on p's side, so that its predictor stays close
      // to the branch (near a transcritical bifurcation a far predictor could
      // converge onto the crossing branch).
      double      a = 0., b = ds;
      BranchPoint xa = p, xb, x;
      AssertThrow(step(p, ds, xb),
                  ExcMessage("corrector step failed while locating a point"));
      int side = 0;
      x        = xb;
      for (unsigned int it = 0; it < 100; ++it)
        {
          if (std::abs(xb.eps - xa.eps) < settings.location_tolerance &&
              (b - a) < 1e-6 * ds)
            break;
          double s = (a * gb - b * ga) / (gb - ga);
          if (!(s > a && s < b))
            s = 0.5 * (a + b);
          BranchPoint trial;
          if (!step(xa, s - a, trial))
            {
              s = 0.5 * (a + b);
              if (!step(xa, s - a, trial))
                break;
            }
          x               = trial;
          const double gs = g(x);
          if (gs == 0.)
            break;
          if ((gs > 0) == (gb > 0))
            {
              b  = s;
              gb = gs;
              xb = x;
              if (side == -1)
                ga *= 0.5;
              side = -1;
            }
          else
            {
              a  = s;
              ga = gs;
              xa = x;
              if (side == +1)
                gb *= 0.5;
              side = +1;
            }
        }
      return x;
    }

    BranchPoint
    Continuation::point_at_eps(const BranchPoint &a,
                               const double       target,
                               const double       ds) const
    {
      BranchPoint b;
      step(a, ds, b);
      return locate(
        a,
        ds,
        [target](const BranchPoint &x) { return x.eps - target; },
        a.eps - target,
        b.eps - target);
    }

    Branch
    Continuation::follow(
      const BranchPoint                              &first,
      const BranchLimits                             &limits,
      const std::function<void(const BranchPoint &)> &on_point) const
    {
      Branch b;
      b.points.push_back(first);
      on_point(first);
      // A branch leaving a bifurcation point starts with the switching step.
      bool   skip_detection = (first.eigenvalues.empty());
      double ds =
        (skip_detection ? settings.switch_step : settings.initial_step);
      while (b.points.size() < settings.max_points)
        {
          const BranchPoint p = b.points.back();
          BranchPoint       r;
          if (!step(p, ds, r, !skip_detection) ||
              r.newton_iterations > 2 * settings.target_iterations + 2 ||
              (!skip_detection &&
               turn_degrees(p, r) > settings.max_turn_degrees))
            {
              ds *= 0.5;
              if (ds < settings.min_step)
                {
                  std::ostringstream msg;
                  msg << "Newton failed at every step down to the minimum step "
                      << settings.min_step << " after eps = " << p.eps
                      << ", V/V0 = " << V_ratio(p)
                      << " (singular or folded configuration?)";
                  b.termination = msg.str();
                  b.failed      = true;
                  break;
                }
              continue;
            }
          const double ds_taken = ds;
          // Without a contact law a shell that touches itself ends the
          // branch, and its point is not a result (with the barrier no
          // step can cross: a crossing would be its failure).
          const std::string contact =
            shell::self_contact(problem.model().curve(), r.q);
          if (!contact.empty())
            {
              std::ostringstream msg;
              msg << "self-contact after eps = " << p.eps
                  << ", V/V0 = " << V_ratio(p) << ": " << contact;
              b.termination = msg.str();
              break;
            }

          if (!skip_detection && r.n_negative != p.n_negative)
            {
              const bool limit = (p.tangent_eps > 0) != (r.tangent_eps > 0);
              const unsigned int k0 = std::min(p.n_negative, r.n_negative);
              const unsigned int k1 = std::max(p.n_negative, r.n_negative);
              std::vector<CriticalPoint> found;
              // With a limit point and a single crossing, that crossing is
              // the limit point's own: locating it as well would be wasted.
              for (unsigned int k = k0; k < k1 && !(limit && k1 - k0 == 1); ++k)
                {
                  CriticalPoint c;
                  c.type  = "bifurcation";
                  c.point = locate(
                    p,
                    ds_taken,
                    [k](const BranchPoint &x) { return x.eigenvalues.at(k); },
                    p.eigenvalues.at(k),
                    r.eigenvalues.at(k));
                  found.push_back(c);
                }
              if (limit)
                {
                  // The crossing nearest the turning point is the limit
                  // point's own eigenvalue.
                  CriticalPoint c;
                  c.type  = "limit";
                  c.point = locate(
                    p,
                    ds_taken,
                    [](const BranchPoint &x) { return x.tangent_eps; },
                    p.tangent_eps,
                    r.tangent_eps);
                  unsigned int nearest = 0;
                  for (unsigned int i = 1; i < found.size(); ++i)
                    if (std::abs(found[i].point.arclength - c.point.arclength) <
                        std::abs(found[nearest].point.arclength -
                                 c.point.arclength))
                      nearest = i;
                  if (found.empty())
                    found.push_back(c);
                  else
                    found[nearest] = c;
                }
              for (CriticalPoint &c : found)
                {
                  Vector<double>     R;
                  FullMatrix<double> J;
                  problem.residual(c.point.q, c.point.eps, R, &J, nullptr);
                  const Stability s = problem.stability(J, true);
                  unsigned int    k = 0;
                  for (unsigned int i = 1; i < s.eigenvalues.size(); ++i)
                    if (std::abs(s.eigenvalues[i]) < std::abs(s.eigenvalues[k]))
                      k = i;
                  c.eigenvector = s.eigenvectors[k];
                  c.mode        = mode_of(c.point, c.eigenvector);
                  b.critical.push_back(c);
                }
            }
          skip_detection = false;

          b.points.push_back(r);
          on_point(r);
          std::ostringstream msg;
          if (r.eps > limits.eps_max)
            msg << "eps > " << limits.eps_max;
          else if (r.eps < limits.eps_min)
            msg << "eps < " << limits.eps_min;
          else if (V_ratio(r) < limits.V_ratio_min)
            msg << "V/V0 < " << limits.V_ratio_min;
          else if (b.points.size() > 10 &&
                   distance_to_step(first, p, r) < 0.5 * ds_taken)
            msg << "returned to its first point (closed loop)";
          if (!msg.str().empty())
            {
              b.termination = msg.str();
              break;
            }
          const double factor =
            static_cast<double>(settings.target_iterations) /
            std::max(1u, r.newton_iterations);
          ds = std::min(settings.max_step,
                        ds * std::min(2., std::max(0.5, factor)));
          if (ds < settings.min_step)
            {
              std::ostringstream msg;
              msg << "the step fell below Continuation/Minimum step "
                  << settings.min_step << " after eps = " << r.eps
                  << ", V/V0 = " << V_ratio(r) << " (the corrector took "
                  << r.newton_iterations << " Newton iterations for a "
                  << "target of " << settings.target_iterations
                  << "; a larger target, or a smaller Minimum step)";
              b.termination = msg.str();
              b.failed      = true;
              break;
            }
        }
      if (b.termination.empty())
        b.termination = "maximum number of points reached";
      return b;
    }

    BranchPoint
    Continuation::switch_branch(const CriticalPoint &c) const
    {
      BranchPoint best;
      double      best_eps = std::numeric_limits<double>::max();
      for (const double sign : {1., -1.})
        {
          BranchPoint start = c.point;
          start.tangent_q   = c.eigenvector;
          start.tangent_q *=
            sign / std::sqrt(metric.matrix_norm_square(c.eigenvector));
          start.tangent_eps = 0.;
          BranchPoint r;
          if (step(start, settings.switch_step, r, false) && r.eps < best_eps)
            {
              best     = start;
              best_eps = r.eps;
            }
        }
      if (best_eps == std::numeric_limits<double>::max())
        throw SolverFailure("could not leave the bifurcation point at eps = " +
                            format(c.point.eps));
      best.arclength = 0.;
      best.eigenvalues.clear(); // no detection on the first step
      return best;
    }
  } // namespace statics
} // namespace mbshell
