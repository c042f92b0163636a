// The exact (Sacado) Jacobian of the static residual, gas law included,
// against central finite differences of the residual on a perfect sphere,
// a dimpled shape and a strongly deformed (buckled-like) shape.

#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/static_scene.h>

#include <cmath>
#include <fstream>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

double
fd_error(const statics::StaticProblem &problem,
         const Vector<double> &        q,
         const double                  eps)
{
  Vector<double>     R, Rp, Rm;
  FullMatrix<double> J;
  problem.residual(q, eps, R, &J, nullptr);
  const double h     = 1e-6;
  double       err   = 0.;
  double       scale = 0.;
  for (unsigned int j = 0; j < q.size(); ++j)
    {
      Vector<double> qp(q), qm(q);
      qp[j] += h;
      qm[j] -= h;
      problem.residual(qp, eps, Rp, nullptr, nullptr);
      problem.residual(qm, eps, Rm, nullptr, nullptr);
      for (unsigned int i = 0; i < q.size(); ++i)
        {
          const double fd = (Rp[i] - Rm[i]) / (2. * h);
          err             = std::max(err, std::abs(fd - J(i, j)));
          scale           = std::max(scale, std::abs(J(i, j)));
        }
    }
  return err / scale;
}

int
main()
{
  std::ofstream             out("output");
  const PhysicalParameters  phys;
  const Scales              scales(phys);
  const shell::BSplineCurve curve(16);

  shell::ReferenceShapeParameters dimple;
  dimple.location = "north";

  // A strongly deformed state: the sphere compressed by 20 % with a P4
  // indentation of amplitude 0.15 and a P3 tilt of the poles.
  Vector<double> deformed = curve.interpolate(
    [](const double xi) {
      const double th = M_PI * xi, c = std::cos(th);
      const double P4 = (35 * std::pow(c, 4) - 30 * c * c + 3) / 8.;
      return 0.8 * (1. - 0.15 * P4) * std::sin(th);
    },
    [](const double xi) {
      const double th = M_PI * xi, c = std::cos(th);
      const double P4 = (35 * std::pow(c, 4) - 30 * c * c + 3) / 8.;
      const double P3 = (5 * c * c * c - 3 * c) / 2.;
      return 0.8 * (1. - 0.15 * P4 + 0.05 * P3) * c;
    });

  const statics::StaticScene sphere(curve, scales, shell::ReferenceShapeParameters());
  const statics::StaticScene dimpled(curve, scales, dimple);
  Vector<double>             compressed(sphere.shape.q);
  compressed *= 0.9;

  const double e1 = fd_error(sphere.problem, compressed, 1.0);
  const double e2 = fd_error(dimpled.problem, dimpled.shape.q, 0.5);
  const double e3 = fd_error(sphere.problem, deformed, 1.5);
  out << "relative FD error below 1e-6:" << std::endl
      << "  perfect sphere (compressed): " << (e1 < 1e-6) << std::endl
      << "  dimpled shape:               " << (e2 < 1e-6) << std::endl
      << "  strongly deformed shape:     " << (e3 < 1e-6) << std::endl;
  std::cout << e1 << " " << e2 << " " << e3 << std::endl;
  MBSHELL_CHECK(e1 < 1e-6 && e2 < 1e-6 && e3 < 1e-6, "Jacobian mismatch");
}
