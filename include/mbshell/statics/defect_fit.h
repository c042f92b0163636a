#ifndef mbshell_statics_defect_fit_h
#define mbshell_statics_defect_fit_h

#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/contact_parameters.h>
#include <mbshell/shell/law_parameters.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/continuation.h>

#include <cmath>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace shell
  {
    class BSplineCurve;
  }

  namespace statics
  {
    /// A measured static state: the overpressure and the volume there.
    struct StaticPoint
    {
      double eps     = 0.;
      double V_ratio = 1.;
    };

    /// The Defect fit subsection of a static study.
    struct DefectFitParameters
    {
      /// The points the north-dimple branch should pass; none: no fit.
      std::vector<StaticPoint> points;
      /// Standard uncertainty of each V/V0: values rounded to two digits
      /// are uniform within +-0.005, so 0.01 / sqrt(12).
      double       uncertainty    = 0.01 / std::sqrt(12.);
      unsigned int max_iterations = 40;

      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Cross-checks after reading (throws BadParameter).
      void
      check() const;
    };

    /**
     * V/V0 of the north-dimple branch of a static case as a function of the
     * defect (theta0, w0), at given overpressures. The branch is followed
     * from eps = 0 to just beyond the largest eps asked; where it crosses an
     * eps more than once (between its folds), the crossing nearest to the
     * point's own V/V0 is the model's value, so that a point on the
     * buckled side is compared with the buckled side.
     */
    class NorthBranchModel
    {
    public:
      NorthBranchModel(const shell::BSplineCurve             &curve,
                       const Scales                          &scales,
                       const shell::ShellLaws                &laws,
                       const shell::ReferenceShapeParameters &shape,
                       const unsigned int                     n_quadrature,
                       const shell::ContactParameters        &contact,
                       const ContinuationSettings            &settings,
                       const BranchLimits                    &limits);

      /// V/V0 at each point's eps; throws std::runtime_error if the
      /// branch ends before one of them.
      std::vector<double>
      operator()(const double                    theta0,
                 const double                    w0,
                 const std::vector<StaticPoint> &points) const;

      /// The shape parameters of the defect (theta0, w0).
      shell::ReferenceShapeParameters
      shape(const double theta0, const double w0) const;

      /// R0 / R_sph of the defect's discrete shape.
      double
      ratio(const double theta0, const double w0) const;

    private:
      static ContinuationSettings
      precise_location(ContinuationSettings s);

      const shell::BSplineCurve            &curve;
      const Scales                          scales;
      const shell::ShellLaws                laws;
      const shell::ReferenceShapeParameters base_shape;
      const unsigned int                    n_quadrature;
      const shell::ContactParameters        contact;
      const ContinuationSettings            settings;
      const BranchLimits                    limits;
    };

    struct DefectFitResult
    {
      double theta0 = 0., w0 = 0.;
      double ratio = 0.; // R0 / R_sph of the fitted shape
      /// Standard uncertainties from the data's uncertainty (linearised),
      /// and the correlation of the two.
      double sigma_theta0 = 0., sigma_w0 = 0., correlation = 0.;
      double rms_residual = 0.;
      /// Sum of squared residuals over uncertainty^2, per degree of
      /// freedom (n - 2): about 1 if the model fits within the data's
      /// uncertainty.
      double              chi2_per_dof = 0.;
      std::vector<double> V_model;
      unsigned int        iterations = 0, branches = 0;
      bool                converged = false;
      std::string         why; // how the iteration ended
    };

    /**
     * The defect (theta0, w0) whose north-dimple branch passes the points
     * best in least squares of V/V0: Levenberg-Marquardt from (theta0, w0),
     * the Jacobian by forward differences (each evaluation one branch).
     * Trial defects outside 1e-3 < theta0 < 1.5, 0 < w0 < 0.9, or whose
     * branch ends early, count as a worse fit. Converged when a step
     * changes both parameters by less than 1e-6 (absolute), the sum of
     * squares by less than 1e-10 of itself, or no step lowers it.
     */
    DefectFitResult
    fit_defect(const NorthBranchModel         &model,
               const std::vector<StaticPoint> &points,
               const double                    theta0,
               const double                    w0,
               const double                    uncertainty,
               const unsigned int              max_iterations);
  } // namespace statics
} // namespace mbshell

#endif
