#include <deal.II/base/exceptions.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/reduced/shape_oscillation.h>

#include <cmath>

namespace mbshell
{
  namespace reduced
  {
    namespace
    {
      using complex = std::complex<double>;

      /// The modified spherical Bessel function k_n(x) times e^x (up to a
      /// constant), 1/x sum_k (n+k)!/(k!(n-k)!) (2x)^(-k): the decaying
      /// radial factor of the liquid's vortical part. The factor e^x, the
      /// same for k_n and k_n' at one s, scales b only; without it e^(-q)
      /// would underflow at high Re.
      complex
      bessel_k(const unsigned int n, const complex x)
      {
        complex sum = 0., term = 1.;
        for (unsigned int k = 0; k <= n; ++k)
          {
            sum += term;
            // (n+k+1)!/((k+1)!(n-k-1)!) / ((n+k)!/(k!(n-k)!)) / (2x)
            term *=
              double(n + k + 1) * double(n - k) / double(k + 1) / (2. * x);
          }
        return sum / x;
      }

      /// k_n'(x) = -k_(n-1)(x) - (n+1)/x k_n(x), times e^x (the same
      /// normalisation for every n).
      complex
      bessel_k_derivative(const unsigned int n, const complex x)
      {
        return -bessel_k(n - 1, x) - double(n + 1) / x * bessel_k(n, x);
      }

      /**
       * Determinant of the interface conditions on the liquid field
       * u = grad(a r^-(n+1) P_n) + curl curl(r b k_n(q r) P_n), q^2 = s Re
       * (doc/theory/shape-oscillations.md): zero shear stress, and the
       * normal stress balance with the surface tension of the displacement
       * u_r / s.
       */
      complex
      dispersion(const unsigned int n,
                 const double       Re,
                 const double       We,
                 const complex      s)
      {
        const double  nu = 1. / Re, sigma = 1. / We, m = n * (n + 1.);
        const complex q = std::sqrt(s / nu); // Re q > 0: decays outwards
        const complex f = bessel_k(n, q), fp = bessel_k_derivative(n, q);
        const double  stiffness = sigma * (n - 1.) * (n + 2.);
        // Shear stress: -2(n+2) a + [-2 q f' + (q^2 + 2m - 2) f] b = 0.
        const complex A11 = -2. * (n + 2.);
        const complex A12 = -2. * q * fp + (q * q + 2. * m - 2.) * f;
        // Normal stress: -p + 2 nu du_r/dr = sigma (n-1)(n+2) u_r / s.
        const complex A21 =
          s + 2. * nu * (n + 1.) * (n + 2.) + stiffness * (n + 1.) / s;
        const complex A22 = 2. * nu * m * (q * fp - f) - stiffness * m * f / s;
        return A11 * A22 - A12 * A21;
      }
    } // namespace

    double
    lamb_frequency(const unsigned int n, const double We)
    {
      return std::sqrt((n - 1.) * (n + 1.) * (n + 2.) / We);
    }

    double
    weak_viscosity_damping(const unsigned int n, const double Re)
    {
      return (n + 2.) * (2. * n + 1.) / Re;
    }

    std::complex<double>
    normal_mode(const unsigned int n, const double Re, const double We)
    {
      AssertThrow(n >= 2,
                  dealii::ExcMessage(
                    "normal_mode: shape mode n = " + std::to_string(n) +
                    " (n >= 2 keeps the volume)"));
      complex s(-weak_viscosity_damping(n, Re), lamb_frequency(n, We));
      for (unsigned int it = 0; it < 50; ++it)
        {
          const complex h  = 1e-7 * std::abs(s);
          const complex D  = dispersion(n, Re, We, s);
          const complex dD = (dispersion(n, Re, We, s + h) - D) / h;
          const complex ds = D / dD;
          s -= ds;
          if (std::abs(ds) < 1e-13 * std::abs(s))
            return s;
        }
      AssertThrow(false,
                  dealii::ExcMessage(
                    "normal_mode: Newton on the dispersion relation did not "
                    "converge for n = " +
                    std::to_string(n) + ", Re = " + format(Re) +
                    ", We = " + format(We)));
      return s;
    }
  } // namespace reduced
} // namespace mbshell
