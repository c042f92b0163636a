// The self-contact barrier of the shell: (1) zero on the sphere, where no
// pair is within the gap; (2) its exact gradient and Hessian against
// central finite differences on three shapes in contact (the north pole
// near the south pole, and just within the gap, where the barrier ends
// (C2), and a waist pinched towards the axis, so that the meridian nears
// its mirror image); zero short of the gap; (3) a step that would push the
// north pole through the south pole is cut by step_bound() so that no pair
// comes closer than the fraction asked, and the cut step does not cross, where
// the full step does.

#include <mbshell/shell/bspline_curve.h>
#include <mbshell/shell/contact_barrier.h>
#include <mbshell/shell/self_contact.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  const double pi = M_PI;

  /// Relative errors of the gradient and Hessian against central
  /// differences of the energy and of the gradient.
  std::pair<double, double>
  fd_errors(const shell::ContactBarrier &c, const Vector<double> &q)
  {
    const unsigned int n = q.size();
    Vector<double>     g(n);
    FullMatrix<double> H(n, n);
    c.add_derivatives(q, g, &H);
    const double h     = 1e-6;
    double       g_err = 0., g_scale = 0., H_err = 0., H_scale = 0.;
    for (unsigned int j = 0; j < n; ++j)
      {
        Vector<double> qp(q), qm(q), gp(n), gm(n);
        qp[j] += h;
        qm[j] -= h;
        const double fd = (c.energy(qp) - c.energy(qm)) / (2. * h);
        g_err           = std::max(g_err, std::abs(fd - g[j]));
        g_scale         = std::max(g_scale, std::abs(g[j]));
        c.add_derivatives(qp, gp, nullptr);
        c.add_derivatives(qm, gm, nullptr);
        for (unsigned int i = 0; i < n; ++i)
          {
            H_err =
              std::max(H_err, std::abs((gp[i] - gm[i]) / (2. * h) - H(i, j)));
            H_scale = std::max(H_scale, std::abs(H(i, j)));
          }
      }
    return {g_err / g_scale, H_err / H_scale};
  }
} // namespace

int
main()
{
  std::ofstream             out = golden_output(1e-6, 1e-10);
  const unsigned int        N   = 32;
  const shell::BSplineCurve curve(N);
  const Vector<double>      sphere =
    curve.interpolate([](double xi) { return std::sin(pi * xi); },
                      [](double xi) { return std::cos(pi * xi); });
  const double                gap = 0.2, stiffness = 50.;
  const shell::ContactBarrier barrier(curve, sphere, gap, stiffness);

  out << "sphere: energy " << barrier.energy(sphere) << ", active pairs "
      << barrier.active_pairs(sphere)
      << ", min distance > gap: " << (barrier.min_distance(sphere) > gap)
      << std::endl;
  MBSHELL_CHECK(barrier.energy(sphere) == 0. &&
                  barrier.active_pairs(sphere) == 0,
                "the sphere is in contact");

  // The north cap pushed down to a height h above the south pole.
  const auto dimple = [&](const double height) {
    const double D = 2. - height;
    return curve.interpolate([](double xi) { return std::sin(pi * xi); },
                             [D](double xi) {
                               return std::cos(pi * xi) -
                                      D * std::exp(-std::pow(xi / 0.3, 2));
                             });
  };
  // x pinched to 0.08 at the equator.
  const Vector<double> waist = curve.interpolate(
    [](double xi) {
      return std::sin(pi * xi) *
             (1. - 0.92 * std::exp(-std::pow((xi - 0.5) / 0.08, 2)));
    },
    [](double xi) { return std::cos(pi * xi); });
  // Out of contact short of the gap: zero energy.
  out << "poles 0.25 apart (gap 0.2): energy " << barrier.energy(dimple(0.25))
      << ", active pairs " << barrier.active_pairs(dimple(0.25)) << std::endl;
  MBSHELL_CHECK(barrier.energy(dimple(0.25)) == 0., "contact beyond the gap");

  const std::vector<std::pair<std::string, Vector<double>>> shapes = {
    {"poles 0.1 apart", dimple(0.1)},
    {"waist at x = 0.08", waist},
    {"poles 0.19 apart (the edge of the gap)", dimple(0.19)}};
  for (const auto &[name, q] : shapes)
    {
      const std::string contact = shell::self_contact(curve, q);
      const auto [g_err, H_err] = fd_errors(barrier, q);
      const unsigned int active = barrier.active_pairs(q);
      std::cout << name << ": " << active << " active pairs, min distance "
                << barrier.min_distance(q) << ", energy " << barrier.energy(q)
                << ", gradient error " << g_err << ", Hessian error " << H_err
                << (contact.empty() ? "" : " (" + contact + ")") << std::endl;
      out << name << ": in contact, no crossing, gradient and Hessian "
          << "match central differences (1e-6, 1e-5): "
          << (active > 0 && contact.empty() && g_err < 1e-6 && H_err < 1e-5)
          << std::endl;
      MBSHELL_CHECK(active > 0, name << ": no pair within the gap");
      MBSHELL_CHECK(contact.empty(), name << ": " << contact);
      MBSHELL_CHECK(g_err < 1e-6 && H_err < 1e-5,
                    name << ": " << g_err << ", " << H_err);
    }

  // A step that moves the dimpled shape 0.3 down at the north pole, where
  // the poles are 0.1 apart: it would cross.
  const Vector<double> q0 = dimple(0.1);
  Vector<double>       dq = dimple(-0.2);
  dq -= q0;
  Vector<double> q_full(q0);
  q_full += dq;
  const double   fraction = 0.1;
  const double   alpha    = barrier.step_bound(q0, dq, fraction);
  Vector<double> q_cut(q0);
  q_cut.add(alpha, dq);
  const double d0         = barrier.min_distance(q0),
               d_cut      = barrier.min_distance(q_cut);
  const bool full_crosses = !shell::self_contact(curve, q_full).empty();
  const bool cut_crosses  = !shell::self_contact(curve, q_cut).empty();
  std::cout << "crossing step: alpha = " << alpha << ", min distance " << d0
            << " -> " << d_cut << ", the full step crosses: " << full_crosses
            << std::endl;
  out << "crossing step: cut (alpha < 1), no pair closer than the fraction, "
         "the full step crosses and the cut one does not: "
      << (alpha < 1. && d_cut >= fraction * std::min(d0, gap) && full_crosses &&
          !cut_crosses)
      << std::endl;
  MBSHELL_CHECK(alpha < 1. && alpha > 0., "alpha " << alpha);
  MBSHELL_CHECK(d_cut >= fraction * std::min(d0, gap), "d_cut " << d_cut);
  MBSHELL_CHECK(full_crosses && !cut_crosses, "crossing");
  // A small step away from contact is not cut.
  Vector<double> away(dq);
  away *= -0.1;
  out << "a step apart is not cut: "
      << (barrier.step_bound(q0, away, fraction) == 1.) << std::endl;
  MBSHELL_CHECK(barrier.step_bound(q0, away, fraction) == 1., "cut apart");
}
