#include <mbshell/core/exceptions.h>
#include <mbshell/reduced/spherical_bubble.h>

#include <Sacado.hpp>

#include <cmath>
#include <sstream>

namespace mbshell
{
  namespace reduced
  {
    SphericalBubble::SphericalBubble(const shell::ShellMaterial &material,
                                     const double                Re,
                                     const double                gamma,
                                     const double                P_G0)
      : mat(material)
      , Re(Re)
      , gamma(gamma)
      , P_G0(P_G0)
    {
    }

    double
    SphericalBubble::gas_pressure(const double R) const
    {
      return P_G0 * std::pow(R, -3. * gamma);
    }

    double
    SphericalBubble::membrane_tension(const double R, const double Rdot) const
    {
      double tau_s, tau_p, tv_s, tv_p;
      shell::membrane_tensions(mat.membrane, mat.G, R, R, tau_s, tau_p);
      const double rate = Rdot / R;
      shell::viscous_tensions(mat, rate, rate, tv_s, tv_p);
      return tau_s + tv_s;
    }

    double
    SphericalBubble::bending_pressure(const double R) const
    {
      // The uniformly dilated unit sphere: lambda = R, lambda k = k0 = 1.
      using AD = Sacado::Fad::SFad<double, 1>;
      const AD               lambda(1, 0, R);
      shell::Deformation<AD> d{lambda, lambda, AD(1.), AD(1.), 1., 1.};
      const auto             K = shell::bending_strains(mat.bending, d);
      const AD               W =
        shell::bending_energy(mat.bending, mat.K_B, lambda, lambda, K[0], K[1]);
      return W.dx(0) / (R * R);
    }

    double
    SphericalBubble::wall_pressure(const double R, const double Rdot) const
    {
      return gas_pressure(R) -
             2. * (membrane_tension(R, Rdot) + mat.inv_We) / R -
             bending_pressure(R) - 4. * Rdot / (Re * R);
    }

    double
    SphericalBubble::acceleration(const double R,
                                  const double Rdot,
                                  const double P_inf) const
    {
      return (wall_pressure(R, Rdot) - P_inf - 1.5 * Rdot * Rdot) / R;
    }

    double
    SphericalBubble::equilibrium_radius(const double P_inf) const
    {
      // p_wall(R, 0) decreases monotonically in R: bisection is safe.
      double lo = 1e-3, hi = 1e3;
      if (!(wall_pressure(lo, 0.) > P_inf && wall_pressure(hi, 0.) < P_inf))
        {
          std::ostringstream s;
          s << "no spherical equilibrium radius in [" << lo << ", " << hi
            << "] for the far-field pressure " << P_inf;
          throw SolverFailure(s.str());
        }
      while (hi - lo > 1e-15 * hi)
        {
          const double mid                           = 0.5 * (lo + hi);
          (wall_pressure(mid, 0.) > P_inf ? lo : hi) = mid;
        }
      return 0.5 * (lo + hi);
    }

    std::complex<double>
    SphericalBubble::breathing_mode(const double P_inf) const
    {
      // Central differences of R'' = a(R, R') about (R_eq, 0).
      const double R = equilibrium_radius(P_inf), h = 1e-6;
      const double k =
        -(acceleration(R + h, 0., P_inf) - acceleration(R - h, 0., P_inf)) /
        (2. * h);
      const double c =
        -(acceleration(R, h, P_inf) - acceleration(R, -h, P_inf)) / (2. * h);
      return -0.5 * c + std::sqrt(std::complex<double>(0.25 * c * c - k));
    }

    RadialIntegrator::RadialIntegrator(const SphericalBubble &bubble,
                                       const Forcing         &forcing,
                                       const double           P_st,
                                       const RadialState     &initial,
                                       const double           tolerance)
      : bubble(bubble)
      , forcing(forcing)
      , P_st(P_st)
      , y(initial)
      , dt_guess(1e-4)
      , dopri(dealii::TimeStepping::DOPRI,
              1.2,
              0.8,
              1e-12,
              1.,
              tolerance,
              1e-2 * tolerance)
    {
    }

    double
    RadialIntegrator::step(const double t_max)
    {
      using V      = dealii::Vector<double>;
      const auto f = [this](const double t, const V &u) {
        V du(2);
        du[0] = u[1];
        du[1] =
          bubble.acceleration(u[0], u[1], forcing.far_field_pressure(t, P_st));
        return du;
      };
      V u(2);
      u[0]               = y.R;
      u[1]               = y.Rdot;
      const double dt    = std::min(dt_guess, t_max - y.t);
      const double t_new = dopri.evolve_one_time_step(f, y.t, dt, u);
      if (!(u[0] > 0.) || !std::isfinite(u[1]))
        {
          std::ostringstream s;
          s << "spherical bubble collapsed or diverged at t = " << y.t
            << " (R = " << u[0] << ")";
          throw SolverFailure(s.str());
        }
      const double taken = t_new - y.t;
      // Keep the controller's guess unless this step was cut short to hit
      // t_max.
      if (dt == dt_guess || dopri.get_status().delta_t_guess < dt_guess)
        dt_guess = dopri.get_status().delta_t_guess;
      y.t    = (t_max - t_new < 1e-14 * std::abs(t_max)) ? t_max : t_new;
      y.R    = u[0];
      y.Rdot = u[1];
      ++steps;
      return taken;
    }

    void
    RadialIntegrator::advance_to(const double t_target)
    {
      while (y.t < t_target)
        step(t_target);
    }
  } // namespace reduced
} // namespace mbshell
