#include <mbshell/shell/membrane_law.h>

#include <Sacado.hpp>

namespace mbshell
{
  namespace shell
  {
    void
    membrane_tensions(const MembraneLaw &law,
                      const double       G,
                      const double       ls,
                      const double       lp,
                      double            &tau_s,
                      double            &tau_p)
    {
      using AD = Sacado::Fad::SFad<double, 2>;
      const AD ls_ad(2, 0, ls), lp_ad(2, 1, lp);
      const AD W = membrane_energy(law, G, ls_ad, lp_ad);
      tau_s      = W.dx(0) / lp;
      tau_p      = W.dx(1) / ls;
    }
  } // namespace shell
} // namespace mbshell
