// The defect fit (statics::fit_defect) recovers a known defect from points
// of its own north-dimple branch: Case I, 24 elements, the exponential
// dimple of theta0 = 0.3, w0 = 0.2 (a branch without folds, doc/readings.md)
// sampled at five overpressures, fitted from theta0 = 0.25, w0 = 0.15. Both
// parameters must come back to 1e-3, the residual must vanish, and the
// uncertainties must be finite. Then the same with the literal defect's
// folded branch (w0 = 0.1, R0/R_sph = 0.999) and a point between its folds
// on the buckled side, which only the crossing nearest to the point's own
// V/V0 matches (its V/V0 must lie well below the one at eps = 0.8, before
// the folds). A wrong sign or scale of the difference Jacobian, or a
// model that takes the first crossing, leaves residuals here.

#include <mbshell/shell/bspline_curve.h>
#include <mbshell/statics/defect_fit.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace mbshell;

namespace
{
  void
  recover(const statics::NorthBranchModel  &model,
          const double                      theta0,
          const double                      w0,
          std::vector<statics::StaticPoint> points,
          const double                      theta0_start,
          const double                      w0_start,
          std::ostream                     &out)
  {
    const std::vector<double> V = model(theta0, w0, points);
    for (unsigned int k = 0; k < points.size(); ++k)
      points[k].V_ratio = V[k];
    const statics::DefectFitResult fit =
      statics::fit_defect(model, points, theta0_start, w0_start, 0.003, 40);
    std::cout << "true theta0 = " << theta0 << ", w0 = " << w0 << "; fitted "
              << fit.theta0 << " +- " << fit.sigma_theta0 << ", " << fit.w0
              << " +- " << fit.sigma_w0 << " (correlation " << fit.correlation
              << "), rms residual " << fit.rms_residual << ", "
              << fit.iterations << " iterations, " << fit.branches
              << " branches: " << fit.why << std::endl;
    out << "theta0 = " << fit.theta0 << ", w0 = " << fit.w0 << std::endl;
    MBSHELL_CHECK(fit.converged, fit.why);
    MBSHELL_CHECK(std::abs(fit.theta0 - theta0) < 1e-3 &&
                    std::abs(fit.w0 - w0) < 1e-3,
                  "fitted " << fit.theta0 << ", " << fit.w0);
    MBSHELL_CHECK(fit.rms_residual < 1e-6, "residual " << fit.rms_residual);
    MBSHELL_CHECK(std::isfinite(fit.sigma_theta0) && fit.sigma_theta0 > 0. &&
                    std::isfinite(fit.sigma_w0) && fit.sigma_w0 > 0.,
                  "uncertainties " << fit.sigma_theta0 << ", " << fit.sigma_w0);
  }
} // namespace

int
main()
{
  std::ofstream                   out = golden_output(0., 1e-3);
  const PhysicalParameters        phys;
  const Scales                    scales(phys);
  const shell::BSplineCurve       curve(24);
  shell::ReferenceShapeParameters shape;
  const statics::NorthBranchModel model(curve,
                                        scales,
                                        shell::ShellLaws(),
                                        shape,
                                        5,
                                        shell::ContactParameters(),
                                        statics::ContinuationSettings(),
                                        statics::BranchLimits());
  recover(model,
          0.3,
          0.2,
          {{0.3, 1.}, {0.6, 1.}, {0.85, 1.}, {1., 1.}, {1.2, 1.}},
          0.25,
          0.15,
          out);

  // The literal defect: theta0 from R0/R_sph = 0.999 at w0 = 0.1.
  shape.location      = shell::ReferenceShapeParameters::Location::north;
  const double theta0 = shell::make_reference_shape(curve, shape).theta0;
  // At eps = 0.9 between the folds (about 0.85 and 1.02): the buckled
  // side's V/V0 (below 0.85) is asked for by a point placed there.
  const std::vector<statics::StaticPoint> literal = {{0.41, 1.},
                                                     {0.8, 1.},
                                                     {0.9, 0.5},
                                                     {1.2, 1.}};
  const std::vector<double>               V       = model(theta0, 0.1, literal);
  std::cout << "literal defect: V/V0 = " << V[1] << " at eps = 0.8, " << V[2]
            << " at eps = 0.9" << std::endl;
  MBSHELL_CHECK(V[2] < V[1] - 0.05,
                "eps = 0.9 not on the buckled side: " << V[2]);
  recover(model, theta0, 0.1, literal, theta0 * 1.2, 0.12, out);
}
