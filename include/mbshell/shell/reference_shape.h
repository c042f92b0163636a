#ifndef mbshell_shell_reference_shape_h
#define mbshell_shell_reference_shape_h

#include <deal.II/lac/vector.h>

#include <mbshell/core/selection.h>

#include <mbshell/shell/bspline_curve.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace shell
  {
    /**
     * Stress-free reference shape (model.md §6): a sphere of radius R_sph with
     * a radial depression r0 = R_sph (1 - w(theta)) at the north pole or at
     * both poles. The profile is interpolated at the knots of the shell's own
     * basis (which regularises the slope discontinuity of the exponential
     * profile at the pole), then all lengths are scaled by the equivalent
     * radius R0 of the discrete shape, so that V0 = 4 pi / 3 exactly.
     *
     * Material labels: the point xi of the curve sits at the polar angle
     * theta(xi) = pi xi - (c/2) sin(2 pi xi) of the reference shape, c the
     * pole grading. Uniform elements in xi are then (1 - c) pi/N long at the
     * poles, where the dimples and their snap-through need resolution, and
     * (1 + c) pi/N at the equator. theta(xi) is odd about both poles, so the
     * pole regularity of the curve is kept.
     */
    /// theta(xi) = pi xi - (c/2) sin(2 pi xi): the polar angle of the
    /// label xi on a meridian graded toward the poles by c (0: uniform).
    double
    graded_polar_angle(const double xi, const double c);

    struct ReferenceShapeParameters
    {
      /// Where the dimples are: none (the perfect sphere), at the north
      /// pole, at both poles.
      enum class Location
      {
        none,
        north,
        both
      };
      enum class Profile
      {
        exponential,
        gaussian
      };
      enum class WidthFrom
      {
        target_ratio,
        theta0
      };
      static const SelectionNames<Location>  location_names;
      static const SelectionNames<Profile>   profile_names;
      static const SelectionNames<WidthFrom> width_from_names;

      Location  location     = Location::none;
      Profile   profile      = Profile::exponential;
      double    w0           = 0.1;
      WidthFrom width_from   = WidthFrom::target_ratio;
      double    theta0       = 0.1;
      double    target_ratio = 0.999; // R0 / R_sph
      double    pole_grading = 0.6;   // c in theta(xi)

      /// Polar angle of the reference point with material label xi.
      double
      theta_of_xi(const double xi) const;

      /// The material label at the polar angle theta (inverse of the above).
      double
      xi_of_theta(const double theta) const;

      /// The Imperfection subsection, bound to the members: the dimple's
      /// profile, depth, width and the pole grading; with with_location
      /// also its Location (a program that runs one scene; a static study
      /// names its dimpled branches instead).
      void
      add_parameters(dealii::ParameterHandler &prm,
                     const bool                with_location = false);
    };

    struct ReferenceShape
    {
      dealii::Vector<double> q;      // dofs, lengths in units of R0
      double                 R_sph;  // reference sphere radius / R0
      double                 theta0; // dimple width used
      double                 ratio;  // R0 / R_sph achieved

      /// Initial gas pressure from mass balance with the reference sphere,
      /// P_G0 V0^gamma = (P_st + 2/(We R_sph)) V_sph^gamma.
      double
      initial_gas_pressure(const double P_st,
                           const double inv_We,
                           const double gamma) const;
    };

    ReferenceShape
    make_reference_shape(const BSplineCurve             &curve,
                         const ReferenceShapeParameters &p);
  } // namespace shell
} // namespace mbshell

#endif
