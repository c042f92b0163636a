#ifndef mbshell_reduced_spherical_bubble_h
#define mbshell_reduced_spherical_bubble_h

#include <deal.II/base/time_stepping.h>
#include <deal.II/lac/vector.h>

#include <mbshell/core/forcing.h>
#include <mbshell/shell/constitutive_laws.h>

#include <complex>

namespace mbshell
{
  namespace reduced
  {
    /**
     * The spherical coated bubble (doc/theory/reduced-model.md): radius R(t)
     * of a shell whose stress-free state is the unit sphere, in an unbounded
     * incompressible liquid. The tensions come from the shell's own laws
     * (shell/constitutive_laws.h) at the stretches lambda_s = lambda_p = R
     * and the stretched curvatures lambda k = 1; the normal stress balance at
     * the wall and the radial potential flow outside give the
     * Rayleigh-Plesset equation
     *   R R'' + 3/2 R'^2 = p_wall(R, R') - P_inf(t),
     *   p_wall = P_G0 R^(-3 gamma) - 2 (tau_el + tau_v + 1/We) / R
     *            - dW_b/dR / R^2 - 4 R' / (Re R),
     * with W_b(R) the bending law's energy per reference area on the sphere
     * (zero for the law of model.md, whose strains lambda k - k0 vanish
     * under a uniform dilatation; not for its reading k - k0).
     */
    class SphericalBubble
    {
    public:
      SphericalBubble(const shell::ShellMaterial &material,
                      const double                Re,
                      const double                gamma,
                      const double                P_G0);

      double
      gas_pressure(const double R) const;

      /// Elastic plus viscous membrane tension (per current length).
      double
      membrane_tension(const double R, const double Rdot) const;

      /// The bending law's share of the wall pressure, dW_b/dR / R^2.
      double
      bending_pressure(const double R) const;

      /// Liquid pressure at the wall.
      double
      wall_pressure(const double R, const double Rdot) const;

      /// R'' from the Rayleigh-Plesset equation.
      double
      acceleration(const double R, const double Rdot, const double P_inf) const;

      /// The static radius under the far-field pressure P_inf.
      double
      equilibrium_radius(const double P_inf) const;

      /// The breathing mode about that radius: the eigenvalue lambda of the
      /// linearised equation x'' = -k x - c x', lambda = -c/2 + i sqrt(k -
      /// c^2/4) (the larger real root if overdamped).
      std::complex<double>
      breathing_mode(const double P_inf) const;

      const shell::ShellMaterial &
      material() const
      {
        return mat;
      }
      double
      reynolds() const
      {
        return Re;
      }

    private:
      shell::ShellMaterial mat;
      double               Re;
      double               gamma;
      double               P_G0;
    };

    struct RadialState
    {
      double t    = 0.;
      double R    = 1.;
      double Rdot = 0.;

      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &t &R &Rdot;
      }
    };

    /**
     * Time integration of the spherical bubble under a forcing signal by the
     * embedded Dormand-Prince 5(4) pair (deal.II TimeStepping), with the
     * local error kept below a tolerance: accurate enough to serve as the
     * oracle of the coupled flow solver.
     */
    class RadialIntegrator
    {
    public:
      RadialIntegrator(const SphericalBubble &bubble,
                       const Forcing         &forcing,
                       const double           P_st,
                       const RadialState     &initial,
                       const double           tolerance = 1e-11);

      /// One accepted step, not beyond t_max; returns the step size.
      double
      step(const double t_max);

      /// Steps until t_target is reached exactly.
      void
      advance_to(const double t_target);

      const RadialState &
      state() const
      {
        return y;
      }
      unsigned int
      n_steps() const
      {
        return steps;
      }

      /// The state and the step control's (checkpoints).
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &y &dt_guess &steps;
      }

    private:
      const SphericalBubble &bubble;
      const Forcing          forcing;
      const double           P_st;
      RadialState            y;
      double                 dt_guess;
      unsigned int           steps = 0;
      dealii::TimeStepping::EmbeddedExplicitRungeKutta<dealii::Vector<double>>
        dopri;
    };
  } // namespace reduced
} // namespace mbshell

#endif
