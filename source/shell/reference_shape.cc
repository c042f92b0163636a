#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/shell/shell_model.h>

#include <cmath>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    const SelectionNames<ReferenceShapeParameters::Location>
      ReferenceShapeParameters::location_names = {{Location::none, "none"},
                                                  {Location::north, "north"},
                                                  {Location::both, "both"}};
    const SelectionNames<ReferenceShapeParameters::Profile>
      ReferenceShapeParameters::profile_names = {
        {Profile::exponential, "exponential"},
        {Profile::gaussian, "gaussian"}};
    const SelectionNames<ReferenceShapeParameters::WidthFrom>
      ReferenceShapeParameters::width_from_names = {
        {WidthFrom::target_ratio, "target ratio"},
        {WidthFrom::theta0, "theta0"}};

    void
    ReferenceShapeParameters::add_parameters(ParameterHandler &prm,
                                             const bool        with_location)
    {
      prm.enter_subsection("Imperfection");
      if (with_location)
        add_selection(prm,
                      "Location",
                      location,
                      location_names,
                      "none: the perfect sphere; north: a dimple at the "
                      "north pole (asymmetric); both: dimples at both poles.");
      add_selection(prm,
                    "Profile",
                    profile,
                    profile_names,
                    "w = w0 exp(-theta/theta0) (exponential, the reference "
                    "study's) or w0 exp(-(theta/theta0)^2).");
      add_parameter(prm,
                    "Amplitude w0",
                    w0,
                    "Depth of the dimple relative to R_sph.",
                    Patterns::Double(0., 0.5));
      add_selection(prm,
                    "Width from",
                    width_from,
                    width_from_names,
                    "Give theta0 directly, or solve theta0 so that the "
                    "discrete shape has R0/R_sph = target ratio.");
      add_parameter(prm,
                    "Width theta0",
                    theta0,
                    "Dimple width (rad), used if Width from = theta0.",
                    Patterns::Double(1e-3, 1.5));
      add_parameter(prm,
                    "Target R0/R_sph",
                    target_ratio,
                    "Equivalent radius over reference sphere radius.",
                    Patterns::Double(0.5, 1.));
      add_parameter(prm,
                    "Pole grading",
                    pole_grading,
                    "c in theta(xi) = pi xi - (c/2) sin(2 pi xi): the shell "
                    "elements are (1-c) pi/N long at the poles and "
                    "(1+c) pi/N at the equator (0: uniform in theta).",
                    Patterns::Double(0., 0.8));
      prm.leave_subsection();
    }

    double
    graded_polar_angle(const double xi, const double c)
    {
      return numbers::PI * xi - 0.5 * c * std::sin(2. * numbers::PI * xi);
    }

    double
    ReferenceShapeParameters::theta_of_xi(const double xi) const
    {
      return graded_polar_angle(xi, pole_grading);
    }

    double
    ReferenceShapeParameters::xi_of_theta(const double theta) const
    {
      // Newton: theta(xi) is monotone (its slope pi (1 - c cos 2 pi xi) is
      // at least pi (1 - c) > 0).
      double xi = theta / numbers::PI;
      for (unsigned int it = 0; it < 50; ++it)
        {
          const double f = theta_of_xi(xi) - theta;
          const double slope =
            numbers::PI * (1. - pole_grading * std::cos(2. * numbers::PI * xi));
          xi -= f / slope;
          if (std::abs(f) < 1e-15)
            break;
        }
      return std::min(std::max(xi, 0.), 1.);
    }

    double
    ReferenceShape::initial_gas_pressure(const double P_st,
                                         const double inv_We,
                                         const double gamma) const
    {
      // V_sph / V0 = R_sph^3 in units of R0.
      return (P_st + 2. * inv_We / R_sph) * std::pow(R_sph, 3. * gamma);
    }

    namespace
    {
      /// Shape in units of R_sph before scaling; returns R0/R_sph.
      double
      build_unscaled(const BSplineCurve             &curve,
                     const ReferenceShapeParameters &p,
                     const double                    theta0,
                     Vector<double>                 &q)
      {
        const double pi = numbers::PI;
        auto         w  = [&](const double theta) {
          using P = ReferenceShapeParameters;
          if (p.location == P::Location::none || p.w0 == 0.)
            return 0.;
          auto one = [&](const double th) {
            return p.profile == P::Profile::gaussian ?
                              p.w0 * std::exp(-(th / theta0) * (th / theta0)) :
                              p.w0 * std::exp(-th / theta0);
          };
          return one(theta) +
                 (p.location == P::Location::both ? one(pi - theta) : 0.);
        };
        q = curve.interpolate(
          [&](const double xi) {
            const double theta = p.theta_of_xi(xi);
            return (1. - w(theta)) * std::sin(theta);
          },
          [&](const double xi) {
            const double theta = p.theta_of_xi(xi);
            return (1. - w(theta)) * std::cos(theta);
          });
        const ShellModel shape(curve, ShellMaterial(), q);
        return std::cbrt(shape.reference_volume() / (4. * pi / 3.));
      }
    } // namespace

    ReferenceShape
    make_reference_shape(const BSplineCurve             &curve,
                         const ReferenceShapeParameters &p)
    {
      using P = ReferenceShapeParameters;
      if (p.location != P::Location::none && !(p.w0 > 0.))
        throw BadParameter("Imperfection/Amplitude w0",
                           format(p.w0),
                           "a positive dimple depth when there is a dimple "
                           "(Location = none for the perfect sphere)");
      ReferenceShape s;
      s.theta0 = p.theta0;
      if (p.location != P::Location::none &&
          p.width_from == P::WidthFrom::target_ratio)
        {
          // R0/R_sph decreases monotonically with theta0: bisection.
          Vector<double> q;
          double         lo = 1e-3, hi = 1.5;
          const double   r_lo = build_unscaled(curve, p, lo, q);
          const double   r_hi = build_unscaled(curve, p, hi, q);
          if (!(r_lo >= p.target_ratio && r_hi <= p.target_ratio))
            throw BadParameter("Imperfection/Target R0/R_sph",
                               format(p.target_ratio),
                               "a value between " + format(r_hi) + " and " +
                                 format(r_lo) + " for w0 = " + format(p.w0) +
                                 " at this resolution");
          for (unsigned int it = 0; it < 100 && hi - lo > 1e-13; ++it)
            {
              const double mid = 0.5 * (lo + hi);
              (build_unscaled(curve, p, mid, q) > p.target_ratio ? lo : hi) =
                mid;
            }
          s.theta0 = 0.5 * (lo + hi);
        }
      const double ratio = build_unscaled(curve, p, s.theta0, s.q);
      s.q /= ratio;
      s.R_sph = 1. / ratio;
      s.ratio = ratio;
      return s;
    }
  } // namespace shell
} // namespace mbshell
