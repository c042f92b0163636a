// The resonance analysis (postprocess/resonance.h) on signals whose answers
// are known:
// 1. a damped oscillation y = 0.2 + 0.05 e^(-0.3 t) cos(2 pi 2.3 t + 0.4)
//    at unevenly spaced times: the least-squares fit returns frequency and
//    damping exactly (to the fit's tolerance), the spectrum's peak lies
//    within 0.005/T of 2.3 (T the record length; it lies 0.83 of a padded
//    bin above a bin, so a wrong interpolation errs by about 0.025/T);
// 2. the step response (eps = 1e-4 from the stress-free state) of the
//    spherical Case I bubble (reduced model, Dormand-Prince at 1e-11):
//    fitted damped frequency and decay rate against the linearised formula
//    of doc/theory/reduced-model.md, omega0^2 = 3 gamma P_G0 - 2/We + 4 G,
//    beta = 2/Re + 2/Re_s, f_d = sqrt(omega0^2 - beta^2) / (2 pi), written
//    here independently of the code's tension evaluation.

#include <mbshell/core/physical_parameters.h>
#include <mbshell/postprocess/resonance.h>
#include <mbshell/reduced/spherical_bubble.h>

#include <cmath>
#include <fstream>

#include "../tests.h"

using namespace mbshell;

int
main()
{
  std::ofstream out = golden_output(1e-6, 1e-9);

  // 1. The known damped oscillation.
  {
    postprocess::Record r;
    for (unsigned int i = 0; i < 1200; ++i)
      {
        const double t = 0.01 * i + 0.003 * std::sin(1. * i);
        r.t.push_back(t);
        r.y.push_back(0.2 + 0.05 * std::exp(-0.3 * t) *
                              std::cos(2. * M_PI * 2.3 * t + 0.4));
      }
    const auto   s      = postprocess::amplitude_spectrum(r, 0.01, 8, 0.5);
    const auto   fit    = postprocess::fit_damped_oscillation(r, s.peak, 0.);
    const double e_f    = std::abs(fit.frequency / 2.3 - 1.);
    const double e_d    = std::abs(fit.damping / 0.3 - 1.);
    const double e_peak = std::abs(s.peak - 2.3) / s.resolution;
    std::cout << "known signal: fit f " << fit.frequency << " damping "
              << fit.damping << " amplitude " << fit.amplitude << " phase "
              << fit.phase << " offset " << fit.offset << " (" << fit.iterations
              << " iterations, rms " << fit.rms_residual << "); spectrum peak "
              << s.peak << " (resolution " << s.resolution << ", bin " << s.bin
              << "), peak error " << e_peak << " / T" << std::endl;
    out << "known signal: the fit returns f, damping, amplitude, phase and "
           "offset within 1e-8: "
        << (e_f < 1e-8 && e_d < 1e-8 && std::abs(fit.amplitude - 0.05) < 1e-9 &&
            std::abs(fit.phase - 0.4) < 1e-8 &&
            std::abs(fit.offset - 0.2) < 1e-9)
        << "; spectrum peak within 0.005/T of 2.3: " << (e_peak < 5e-3)
        << std::endl;
    MBSHELL_CHECK(fit.converged && e_f < 1e-8 && e_d < 1e-8,
                  "fit: f off by " << e_f << ", damping by " << e_d);
    MBSHELL_CHECK(e_peak < 5e-3, "spectrum peak off by " << e_peak << " / T");
  }

  // 2. The spherical Case I bubble's step response against linear theory.
  {
    const PhysicalParameters phys;
    const Scales             sc(phys);
    const auto   mat = shell::material_from_scales(sc, {shell::MooneyRivlin()});
    const double P_G0 = sc.P_st + 2. / sc.We;
    const reduced::SphericalBubble bubble(mat, sc.Re, sc.gamma, P_G0);
    Forcing                        forcing;
    forcing.type      = Forcing::Type::step;
    forcing.amplitude = 1e-4;
    reduced::RadialIntegrator integ(bubble,
                                    forcing,
                                    sc.P_st,
                                    reduced::RadialState());
    postprocess::Record       r;
    const double dt = 0.02; // 1/ omega units: ~160 samples per period
    for (unsigned int i = 0; i <= 3000; ++i)
      {
        integ.advance_to(dt * i);
        r.t.push_back(dt * i);
        r.y.push_back(integ.state().R);
      }
    const double omega0 =
      std::sqrt(3. * sc.gamma * P_G0 - 2. / sc.We + 4. * mat.G);
    const double beta = 2. / sc.Re + 2. * mat.inv_Re_s;
    const double f_d  = std::sqrt(omega0 * omega0 - beta * beta) / (2. * M_PI);
    const auto   s    = postprocess::amplitude_spectrum(r, dt, 8, 0.05);
    const auto   fit  = postprocess::fit_damped_oscillation(r, s.peak, 0.);
    const double e_f  = std::abs(fit.frequency / f_d - 1.);
    const double e_d  = std::abs(fit.damping / beta - 1.);
    const double e_peak = std::abs(s.peak - f_d) / s.resolution;
    std::cout << "Case I sphere: fit f " << fit.frequency << " +- "
              << fit.frequency_std << ", damping " << fit.damping << " +- "
              << fit.damping_std << "; formula f_d " << f_d << ", beta " << beta
              << "; peak " << s.peak << " (1/T " << s.resolution << ")"
              << std::endl;
    out << "Case I sphere: f_d = " << f_d << " per unit time 1/omega ("
        << 2. * M_PI * f_d * phys.frequency_MHz << " MHz), beta = " << beta
        << "; fit within 1e-4 in f and 1e-3 in beta: "
        << (e_f < 1e-4 && e_d < 1e-3)
        << "; spectrum peak within 0.005/T: " << (e_peak < 5e-3) << std::endl;
    MBSHELL_CHECK(e_f < 1e-4 && e_d < 1e-3,
                  "sphere: f off by " << e_f << ", damping by " << e_d);
    MBSHELL_CHECK(e_peak < 5e-3, "sphere: peak off by " << e_peak << " / T");
  }
}
