// The defect fitted to measured static points (statics/defect_fit.h).

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/shell/bspline_curve.h>
#include <mbshell/statics/defect_fit.h>
#include <mbshell/statics/static_scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mbshell
{
  namespace statics
  {
    using namespace dealii;

    void
    DefectFitParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Defect fit");
      prm.declare_entry(
        "Points",
        "",
        Patterns::Map(Patterns::Double(), Patterns::Double(0.), 0, 1000),
        "Static points eps:V/V0 (e.g. 0.41:0.95, 0.80:0.89) that the "
        "north-dimple branch should pass. Empty: no fit. Otherwise the study "
        "first fits theta0 and w0 of Imperfection (starting from its Width "
        "and Amplitude w0), writes defect-fit.csv and defect-fit-points.csv, "
        "and follows its dimpled branches with the fitted defect.");
      prm.add_action("Points", [this](const std::string &text) {
        points.clear();
        for (const std::string &pair : Utilities::split_string_list(text))
          {
            const auto two = Utilities::split_string_list(pair, ':');
            points.push_back({Utilities::string_to_double(two[0]),
                              Utilities::string_to_double(two[1])});
          }
      });
      add_parameter(prm,
                    "Data uncertainty",
                    uncertainty,
                    "Standard uncertainty of each V/V0 (default: values "
                    "given to two digits, 0.01 / sqrt(12)); it scales the "
                    "parameters' uncertainties and chi^2.",
                    Patterns::Double(1e-12));
      add_parameter(prm,
                    "Maximum iterations",
                    max_iterations,
                    "Levenberg-Marquardt iterations before the fit stops "
                    "as not converged.",
                    Patterns::Integer(1, 1000));
      prm.leave_subsection();
    }

    void
    DefectFitParameters::check() const
    {
      if (!points.empty() && points.size() < 2)
        throw BadParameter("Defect fit/Points",
                           std::to_string(points.size()) + " point",
                           "none, or at least two points to fit theta0 and "
                           "w0");
      for (const auto &pt : points)
        if (!(pt.eps > 0.))
          throw BadParameter("Defect fit/Points",
                             format(pt.eps) + ":" + format(pt.V_ratio),
                             "points at eps > 0 (the branch starts at 0)");
    }

    NorthBranchModel::NorthBranchModel(
      const shell::BSplineCurve             &curve,
      const Scales                          &scales,
      const shell::ShellLaws                &laws,
      const shell::ReferenceShapeParameters &shape,
      const unsigned int                     n_quadrature,
      const shell::ContactParameters        &contact,
      const ContinuationSettings            &settings,
      const BranchLimits                    &limits)
      : curve(curve)
      , scales(scales)
      , laws(laws)
      , base_shape(shape)
      , n_quadrature(n_quadrature)
      , contact(contact)
      , settings(precise_location(settings))
      , limits(limits)
    {
    }

    ContinuationSettings
    NorthBranchModel::precise_location(ContinuationSettings s)
    {
      // The model is differentiated by differences of 1e-5: its points are
      // located to far below that.
      s.location_tolerance = std::min(s.location_tolerance, 1e-11);
      return s;
    }

    double
    NorthBranchModel::ratio(const double theta0, const double w0) const
    {
      return shell::make_reference_shape(curve, shape(theta0, w0)).ratio;
    }

    shell::ReferenceShapeParameters
    NorthBranchModel::shape(const double theta0, const double w0) const
    {
      shell::ReferenceShapeParameters s = base_shape;
      s.location   = shell::ReferenceShapeParameters::Location::north;
      s.width_from = shell::ReferenceShapeParameters::WidthFrom::theta0;
      s.theta0     = theta0;
      s.w0         = w0;
      return s;
    }

    std::vector<double>
    NorthBranchModel::operator()(const double                    theta0,
                                 const double                    w0,
                                 const std::vector<StaticPoint> &points) const
    {
      const StaticScene scene(
        curve, scales, laws, shape(theta0, w0), n_quadrature, contact);
      const Continuation cont(scene.problem, settings);
      BranchLimits       to_last = limits;
      double             eps_max = 0.;
      for (const auto &pt : points)
        eps_max = std::max(eps_max, pt.eps);
      to_last.eps_max = std::min(limits.eps_max, eps_max + 0.05);
      const Branch b  = cont.follow(cont.start(scene.shape.q, 0.), to_last);

      std::vector<double> V(points.size());
      for (unsigned int k = 0; k < points.size(); ++k)
        {
          double best = std::numeric_limits<double>::quiet_NaN();
          for (unsigned int i = 0; i + 1 < b.points.size(); ++i)
            {
              const BranchPoint &p = b.points[i], &r = b.points[i + 1];
              if (!brackets(p, r, points[k].eps))
                continue;
              const double v = cont.V_ratio(
                cont.point_at_eps(p, points[k].eps, cont.step_between(p, r)));
              if (std::isnan(best) || std::abs(v - points[k].V_ratio) <
                                        std::abs(best - points[k].V_ratio))
                best = v;
            }
          if (std::isnan(best))
            throw std::runtime_error(
              "the north-dimple branch of theta0 = " + format(theta0) +
              ", w0 = " + format(w0) + " does not reach eps = " +
              format(points[k].eps) + " (" + b.termination + ")");
          V[k] = best;
        }
      return V;
    }

    namespace
    {
      using Pair = std::array<double, 2>;

      bool
      admissible(const Pair &x)
      {
        return x[0] > 1e-3 && x[0] < 1.5 && x[1] > 0. && x[1] < 0.9;
      }

      double
      sum_of_squares(const std::vector<double>      &V,
                     const std::vector<StaticPoint> &points)
      {
        double s = 0.;
        for (unsigned int k = 0; k < points.size(); ++k)
          s += std::pow(V[k] - points[k].V_ratio, 2);
        return s;
      }
    } // namespace

    DefectFitResult
    fit_defect(const NorthBranchModel         &model,
               const std::vector<StaticPoint> &points,
               const double                    theta0,
               const double                    w0,
               const double                    uncertainty,
               const unsigned int              max_iterations)
    {
      AssertThrow(points.size() >= 2,
                  ExcMessage("a defect fit needs at least two points"));
      DefectFitResult result;
      // The model's V/V0 at x, or nothing where x is outside the bounds or
      // its branch ends early (a worse fit for the iteration).
      const auto evaluate = [&](const Pair &x, std::vector<double> &V) {
        if (!admissible(x))
          return false;
        ++result.branches;
        try
          {
            V = model(x[0], x[1], points);
            return true;
          }
        catch (const std::exception &)
          {
            return false;
          }
      };

      Pair                x{{theta0, w0}};
      std::vector<double> V;
      if (!evaluate(x, V))
        throw std::runtime_error(
          "Defect fit: the starting defect theta0 = " + format(theta0) +
          ", w0 = " + format(w0) +
          " is outside 1e-3 < theta0 < 1.5, 0 < w0 < 0.9, or its branch does "
          "not reach every point");
      double                             S      = sum_of_squares(V, points);
      double                             lambda = 1e-3;
      std::vector<std::array<double, 2>> J(points.size());
      const auto                         jacobian = [&]() {
        for (unsigned int j = 0; j < 2; ++j)
          {
            Pair         xh = x;
            const double h = 1e-5 * std::max(0.1, std::abs(x[j]));
            xh[j] += h;
            std::vector<double> Vh;
            if (!evaluate(xh, Vh))
              {
                xh[j] = x[j] - h;
                if (!evaluate(xh, Vh))
                  return false;
              }
            for (unsigned int k = 0; k < points.size(); ++k)
              J[k][j] = (Vh[k] - V[k]) / (xh[j] - x[j]);
          }
        return true;
      };
      // J^T J and J^T r.
      const auto normal_equations = [&](std::array<double, 3> &A, Pair &g) {
        A = {{0., 0., 0.}};
        g = {{0., 0.}};
        for (unsigned int k = 0; k < points.size(); ++k)
          {
            const double r = V[k] - points[k].V_ratio;
            A[0] += J[k][0] * J[k][0];
            A[1] += J[k][0] * J[k][1];
            A[2] += J[k][1] * J[k][1];
            g[0] += J[k][0] * r;
            g[1] += J[k][1] * r;
          }
      };

      std::array<double, 3> A;
      Pair                  g;
      result.why = "maximum iterations reached";
      for (unsigned int it = 0; it < max_iterations && !result.converged; ++it)
        {
          result.iterations = it + 1;
          if (!jacobian())
            {
              result.why = "no admissible neighbour for the Jacobian";
              break;
            }
          normal_equations(A, g);
          // Levenberg-Marquardt: raise lambda until a step lowers S.
          bool accepted = false;
          while (!accepted && lambda < 1e12)
            {
              const double a = A[0] * (1. + lambda), b = A[1],
                           c   = A[2] * (1. + lambda);
              const double det = a * c - b * b;
              const Pair   dx{
                {-(c * g[0] - b * g[1]) / det, -(a * g[1] - b * g[0]) / det}};
              const Pair          trial{{x[0] + dx[0], x[1] + dx[1]}};
              std::vector<double> Vt;
              const double        S_new = det > 0. && evaluate(trial, Vt) ?
                                            sum_of_squares(Vt, points) :
                                            std::numeric_limits<double>::infinity();
              if (S_new <= S)
                {
                  accepted = true;
                  result.converged =
                    (std::abs(dx[0]) < 1e-6 && std::abs(dx[1]) < 1e-6) ||
                    S - S_new <= 1e-10 * S;
                  x      = trial;
                  V      = Vt;
                  S      = S_new;
                  lambda = std::max(lambda / 10., 1e-12);
                }
              else
                lambda *= 10.;
            }
          if (!accepted)
            {
              // No step, however short, lowers S: a minimum to the
              // precision of the model.
              result.converged = true;
              result.why       = "converged: no shorter step lowers the sum";
              break;
            }
          if (result.converged)
            result.why = "converged";
        }

      // Uncertainties from the Jacobian at the solution.
      if (jacobian())
        {
          normal_equations(A, g);
          const double det    = A[0] * A[2] - A[1] * A[1];
          const double u2     = uncertainty * uncertainty;
          result.sigma_theta0 = std::sqrt(u2 * A[2] / det);
          result.sigma_w0     = std::sqrt(u2 * A[0] / det);
          result.correlation  = -A[1] / std::sqrt(A[0] * A[2]);
        }
      else
        result.sigma_theta0 = result.sigma_w0 = result.correlation =
          std::numeric_limits<double>::quiet_NaN();
      result.theta0       = x[0];
      result.w0           = x[1];
      result.ratio        = model.ratio(x[0], x[1]);
      result.V_model      = V;
      result.rms_residual = std::sqrt(S / points.size());
      result.chi2_per_dof =
        points.size() > 2 ?
          S / (uncertainty * uncertainty) / (points.size() - 2.) :
          std::numeric_limits<double>::quiet_NaN();
      return result;
    }
  } // namespace statics
} // namespace mbshell
