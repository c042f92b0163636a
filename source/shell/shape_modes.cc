#include <deal.II/base/quadrature_lib.h>

#include <mbshell/shell/shape_modes.h>

#include <cmath>
#include <functional>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    namespace
    {
      /// Generic projection of f(xi) on Legendre polynomials of cos theta.
      std::vector<double>
      legendre_projection(
        const ShellModel     &model,
        const Vector<double> &q,
        const unsigned int    n_max,
        const std::function<
          double(unsigned int, double, const CurvePoint<double> &)> &f)
      {
        const BSplineCurve &curve = model.curve();
        const double        zc    = model.centroid_z(q);
        const QGauss<1>     gauss(8);
        const double        h = curve.element_length();
        std::vector<double> c(n_max + 1, 0.), P(n_max + 1);
        for (unsigned int e = 0; e < curve.n_elements(); ++e)
          {
            const auto ce = curve.gather(q, e);
            for (unsigned int iq = 0; iq < gauss.size(); ++iq)
              {
                const double t        = gauss.point(iq)[0];
                const auto   p        = BSplineCurve::evaluate_local(ce, t, h);
                const double dz       = p.z - zc;
                const double r2       = p.x * p.x + dz * dz;
                const double theta    = std::atan2(p.x, dz);
                const double theta_xi = (dz * p.x_xi - p.x * p.z_xi) / r2;
                const double mu       = std::cos(theta);
                P[0]                  = 1.;
                if (n_max > 0)
                  P[1] = mu;
                for (unsigned int n = 2; n <= n_max; ++n)
                  P[n] =
                    ((2. * n - 1.) * mu * P[n - 1] - (n - 1.) * P[n - 2]) / n;
                const double w = f(e, t, p) * std::sin(theta) * theta_xi *
                                 gauss.weight(iq) * h;
                for (unsigned int n = 0; n <= n_max; ++n)
                  c[n] += (2. * n + 1.) / 2. * P[n] * w;
              }
          }
        return c;
      }
    } // namespace

    std::vector<double>
    shape_modes(const ShellModel     &model,
                const Vector<double> &q,
                const unsigned int    n_max)
    {
      const double zc = model.centroid_z(q);
      return legendre_projection(model,
                                 q,
                                 n_max,
                                 [zc](unsigned int,
                                      double,
                                      const CurvePoint<double> &p) {
                                   return std::hypot(p.x, p.z - zc);
                                 });
    }

    std::vector<double>
    normal_displacement_modes(const ShellModel     &model,
                              const Vector<double> &q,
                              const Vector<double> &dq,
                              const unsigned int    n_max)
    {
      const BSplineCurve &curve = model.curve();
      const double        h     = curve.element_length();
      return legendre_projection(
        model,
        q,
        n_max,
        [&](unsigned int e, double t, const CurvePoint<double> &p) {
          const auto d =
            BSplineCurve::evaluate_local(curve.gather(dq, e), t, h);
          const double s = std::hypot(p.x_xi, p.z_xi);
          // outward normal n = (-z_xi, x_xi) / s
          return (-p.z_xi * d.x + p.x_xi * d.z) / s;
        });
    }

    unsigned int
    dominant_mode(const std::vector<double> &c)
    {
      unsigned int best = 0;
      for (unsigned int n = 1; n < c.size(); ++n)
        if (std::abs(c[n]) > std::abs(c[best]))
          best = n;
      return best;
    }
  } // namespace shell
} // namespace mbshell
