#ifndef mbshell_tests_damped_fit_h
#define mbshell_tests_damped_fit_h

// Frequency and decay rate of a damped oscillation x(t) = A e^(-beta t)
// cos(omega_d t + phi) sampled at times t_i: omega_d from the mean spacing of
// the zero crossings (linear interpolation), beta from the decay of the
// successive extrema (parabolic interpolation through three samples), the
// first crossing and extremum skipped (start-up transient).

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <vector>

struct DampedFit
{
  double       omega_d = 0., beta = 0.;
  unsigned int n_crossings = 0, n_extrema = 0;
};

inline DampedFit
fit_damped_oscillation(const std::vector<double> &t,
                       const std::vector<double> &x)
{
  std::vector<double> crossings, extrema, extremum_times;
  for (unsigned int i = 1; i + 1 < x.size(); ++i)
    {
      if (x[i] * x[i + 1] < 0.)
        crossings.push_back(t[i] +
                            (t[i + 1] - t[i]) * x[i] / (x[i] - x[i + 1]));
      if ((x[i] - x[i - 1]) * (x[i + 1] - x[i]) < 0.)
        {
          // Parabola through three samples (uniform spacing assumed).
          const double a = 0.5 * (x[i + 1] - 2. * x[i] + x[i - 1]);
          const double b = 0.5 * (x[i + 1] - x[i - 1]);
          extrema.push_back(std::abs(x[i] - b * b / (4. * a)));
          extremum_times.push_back(t[i] - 0.5 * b / a * (t[i + 1] - t[i]));
        }
    }
  DampedFit f;
  f.n_crossings = crossings.size();
  f.n_extrema   = extrema.size();
  if (crossings.size() < 3 || extrema.size() < 3)
    return f;
  const unsigned int nc = crossings.size() - 1, ne = extrema.size() - 1;
  f.omega_d = M_PI * (nc - 1) / (crossings[nc] - crossings[1]);
  f.beta    = std::log(extrema[1] / extrema[ne]) /
           (extremum_times[ne] - extremum_times[1]);
  return f;
}

/// Least-squares fit of x(t) = e^(-beta t) (C1 cos(omega_d t) +
/// C2 sin(omega_d t)) + c over the samples with t >= t_start (Gauss-Newton
/// from the crossing/extremum estimate): uses every sample, and the offset c
/// absorbs a mean shift (second-order mode coupling) that would bias the
/// ratio of single extrema when the decay over the record is small.
inline DampedFit
least_squares_damped_fit(const std::vector<double> &t,
                         const std::vector<double> &x,
                         const double               t_start)
{
  DampedFit f = fit_damped_oscillation(t, x);
  if (f.n_crossings < 3 || f.n_extrema < 3)
    return f;
  double                     p[5] = {0., 0., 0., f.beta, f.omega_d};
  dealii::FullMatrix<double> JtJ(5, 5);
  dealii::Vector<double>     Jtr(5), update(5);
  for (unsigned int it = 0; it < 30; ++it)
    {
      JtJ = 0.;
      Jtr = 0.;
      for (unsigned int i = 0; i < t.size(); ++i)
        if (t[i] >= t_start)
          {
            const double e = std::exp(-p[3] * t[i]), c = std::cos(p[4] * t[i]),
                         s           = std::sin(p[4] * t[i]);
            const double oscillation = e * (p[0] * c + p[1] * s);
            // In the first iteration only the linear parameters move.
            const double J[5] = {e * c,
                                 e * s,
                                 1.,
                                 it == 0 ? 0. : -t[i] * oscillation,
                                 it == 0 ? 0. :
                                           e * t[i] * (p[1] * c - p[0] * s)};
            const double r    = x[i] - oscillation - p[2];
            for (unsigned int a = 0; a < 5; ++a)
              {
                Jtr(a) += J[a] * r;
                for (unsigned int b = 0; b < 5; ++b)
                  JtJ(a, b) += J[a] * J[b];
              }
          }
      if (it == 0)
        for (unsigned int a = 3; a < 5; ++a)
          JtJ(a, a) = 1.;
      JtJ.gauss_jordan();
      JtJ.vmult(update, Jtr);
      for (unsigned int a = 0; a < 5; ++a)
        p[a] += update(a);
      if (it > 0 && std::abs(update(4)) < 1e-12 * std::abs(p[4]) &&
          std::abs(update(3)) < 1e-12 * std::abs(p[4]))
        break;
    }
  f.beta    = p[3];
  f.omega_d = p[4];
  return f;
}

#endif
