// The exact normal mode of a clean bubble's shape oscillation
// (reduced::normal_mode, doc/theory/shape-oscillations.md) in its classical
// limits: as Re grows, its frequency tends to Lamb's and its decay rate to
// the weak-viscosity rate (n + 2)(2n + 1)/Re, the relative difference of the
// rate falling like Re^(-1/2) (a vortical layer of thickness (2/(Re
// omega))^(1/2)). Checked for n = 2, 3, 4 at Case I's We: the difference
// shrinks by a factor 10 (within 20 %) for each factor 100 in Re, and at Re =
// 1e8 the frequency is Lamb's to 1e-6 and the rate the weak-viscosity one to
// 1e-3.

#include <mbshell/reduced/shape_oscillation.h>

#include <fstream>
#include <iomanip>
#include <vector>

#include "../tests.h"

using namespace mbshell;

int
main()
{
  // The dispersion relation is solved to round-off: 1e-6 relative.
  std::ofstream out = golden_output(1e-6, 1e-14);
  const double  We = 49.3931; // Case I: sigma = 0.051 N/m, R0 = 3.996 um, 1 MHz
  bool          scaling = true, limit = true;
  for (unsigned int n = 2; n <= 4; ++n)
    {
      const double        omega_lamb = reduced::lamb_frequency(n, We);
      std::vector<double> beta_difference;
      for (const double Re : {1e4, 1e6, 1e8})
        {
          const auto   s = reduced::normal_mode(n, Re, We);
          const double d_beta =
            -s.real() / reduced::weak_viscosity_damping(n, Re) - 1.;
          const double d_omega = s.imag() / omega_lamb - 1.;
          beta_difference.push_back(d_beta);
          out << "n = " << n << ", Re = " << Re
              << ": beta/beta_weak - 1 = " << d_beta
              << ", omega_d/omega_Lamb - 1 = " << d_omega << std::endl;
          std::cout << "n = " << n << ", Re = " << Re
                    << ": beta/beta_weak - 1 = " << std::setprecision(4)
                    << d_beta << ", omega_d/omega_Lamb - 1 = " << d_omega
                    << std::endl;
          if (Re == 1e8)
            limit =
              limit && std::abs(d_omega) < 1e-6 && std::abs(d_beta) < 1e-3;
        }
      for (unsigned int i = 0; i + 1 < beta_difference.size(); ++i)
        {
          const double ratio = beta_difference[i] / beta_difference[i + 1];
          scaling            = scaling && ratio > 8. && ratio < 12.;
        }
    }
  out << "decay-rate difference to the weak-viscosity rate falls like "
         "Re^(-1/2): "
      << scaling << std::endl
      << "at Re = 1e8: Lamb's frequency to 1e-6, weak-viscosity rate to "
         "1e-3: "
      << limit << std::endl;
  MBSHELL_CHECK(scaling && limit, "normal-mode limits");
}
