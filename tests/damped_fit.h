#ifndef mbshell_tests_damped_fit_h
#define mbshell_tests_damped_fit_h

// Frequency and decay rate of a damped oscillation x(t) = A e^(-beta t)
// cos(omega_d t + phi) sampled at times t_i: omega_d from the mean spacing of
// the zero crossings (linear interpolation), beta from the decay of the
// successive extrema (parabolic interpolation through three samples), the
// first crossing and extremum skipped (start-up transient).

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

#endif
