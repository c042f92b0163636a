// The damping of a linear mode by fixed-step BDF (time::bdf_amplification)
// and the step limit that keeps BDF damping the bubble's breathing mode
// (time::damping_step_limit with SphericalBubble::breathing_mode).
// * BDF1 and BDF2 against their closed forms, 1/|1 - z| and the roots of
//   (3/2 - z) r^2 - 2 r + 1/2, and BDF2's A-stability on a grid of the left
//   half-plane;
// * BDF3 is not A-stable: the Case I breathing mode at 0.1 MHz with T/250,
//   z = lambda 2 pi/250, grows (amplification above 1), with T/500 it
//   decays; far out on the negative axis (z = -1000) it damps by more than 10;
// * the limit: at it the amplification is at most exp(Re(lambda) dt / 2),
//   0.5 % beyond it not; BDF2 needs none.

#include <mbshell/core/physical_parameters.h>
#include <mbshell/reduced/spherical_bubble.h>
#include <mbshell/time/bdf.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <iostream>

#include "../tests.h"

using namespace mbshell;
using C = std::complex<double>;

int
main()
{
  std::ofstream out = golden_output(1e-6, 1e-12);

  double e1 = 0., e2 = 0., worst2 = 0.;
  for (const C z : {C(-0.3, 0.), C(-0.01, 0.5), C(-2., 3.), C(0.2, -0.1)})
    {
      e1        = std::max(e1,
                    std::abs(time::bdf_amplification(1, z) -
                             1. / std::abs(1. - z)));
      const C a = 1.5 - z, d = std::sqrt(C(4.) - 2. * a);
      e2 = std::max(e2,
                    std::abs(time::bdf_amplification(2, z) -
                             std::max(std::abs((2. + d) / (2. * a)),
                                      std::abs((2. - d) / (2. * a)))));
    }
  for (double x = -5.; x <= -1e-3; x += 0.25)
    for (double y = -5.; y <= 5.; y += 0.25)
      worst2 = std::max(worst2, time::bdf_amplification(2, C(x, y)));
  out << "BDF1 as 1/|1 - z|: " << (e1 < 1e-12) << std::endl;
  out << "BDF2 as its quadratic's roots: " << (e2 < 1e-12) << std::endl;
  out << "BDF2 damps the left half-plane: " << (worst2 <= 1. + 1e-12)
      << std::endl;
  MBSHELL_CHECK(e1 < 1e-12, "BDF1 amplification off by " << e1);
  MBSHELL_CHECK(e2 < 1e-12, "BDF2 amplification off by " << e2);
  MBSHELL_CHECK(worst2 <= 1. + 1e-12, "BDF2 amplifies: " << worst2);

  // Case I at 0.1 MHz, the stress-free sphere.
  PhysicalParameters phys;
  phys.frequency_MHz = 0.1;
  const Scales sc(phys);
  const auto   mat = shell::material_from_scales(sc, {shell::MooneyRivlin()});
  const reduced::SphericalBubble bubble(mat,
                                        sc.Re,
                                        sc.gamma,
                                        sc.P_st + 2. / sc.We);
  const C                        lambda = bubble.breathing_mode(sc.P_st);
  out << "breathing mode: f0 = " << std::abs(lambda) * phys.frequency_MHz
      << " MHz, damping ratio " << -lambda.real() / std::abs(lambda)
      << std::endl;
  const double T      = 2. * M_PI;
  const double g250   = time::bdf_amplification(3, lambda * (T / 250.));
  const double g500   = time::bdf_amplification(3, lambda * (T / 500.));
  const double g_real = time::bdf_amplification(3, C(-1000., 0.));
  out << "BDF3 at T/250: amplification " << g250 << " (grows " << (g250 > 1.)
      << "), at T/500 " << g500 << " (decays " << (g500 < 1.)
      << "), at z = -1000: " << g_real << std::endl;
  MBSHELL_CHECK(g250 > 1. && g500 < 1. && g_real < 0.1,
                "BDF3 amplifications " << g250 << " " << g500 << " " << g_real);

  const double limit = time::damping_step_limit(3, lambda, T / 100.);
  const auto   damps = [&](const double dt) {
    return time::bdf_amplification(3, lambda * dt) <=
           std::exp(0.5 * lambda.real() * dt);
  };
  out << "BDF3 limit: T/" << std::lround(T / limit)
      << ", f0 dt = " << limit * std::abs(lambda) / T << "; damps at it "
      << damps(limit) << ", not 0.5 % beyond " << !damps(1.005 * limit)
      << std::endl;
  MBSHELL_CHECK(damps(limit) && !damps(1.005 * limit),
                "the limit " << limit << " is not where the damping fails");
  const double limit2 = time::damping_step_limit(2, lambda, T / 100.);
  out << "BDF2 limit: none below T/100 " << (limit2 == T / 100.) << std::endl;
  MBSHELL_CHECK(limit2 == T / 100., "BDF2 limited to " << limit2);
}
