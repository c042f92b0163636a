#ifndef mbshell_reduced_shape_oscillation_h
#define mbshell_reduced_shape_oscillation_h

#include <complex>

namespace mbshell
{
  namespace reduced
  {
    /**
     * Small shape oscillations r = R0 (1 + zeta(t) P_n(cos theta)), n >= 2,
     * of a clean gas bubble (surface tension only, no shear stress on the
     * liquid, massless gas of uniform pressure) in an unbounded viscous
     * liquid, in the units of the code (R0 = 1, liquid density 1, viscosity
     * 1/Re, surface tension 1/We). doc/theory/shape-oscillations.md derives
     * the normal modes zeta ~ exp(s t), s = -beta + i omega_d.
     */
    /// Lamb's inviscid frequency, omega_n^2 = (n - 1)(n + 1)(n + 2) / We.
    double
    lamb_frequency(const unsigned int n, const double We);

    /// The weak-viscosity (irrotational) decay rate (n + 2)(2n + 1) / Re.
    double
    weak_viscosity_damping(const unsigned int n, const double Re);

    /// The exact normal mode: the root s of the dispersion relation of the
    /// viscous problem next to -beta_weak + i omega_Lamb (Newton in the
    /// complex plane). Throws if it does not converge.
    std::complex<double>
    normal_mode(const unsigned int n, const double Re, const double We);
  } // namespace reduced
} // namespace mbshell

#endif
