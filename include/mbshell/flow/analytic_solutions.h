#ifndef mbshell_flow_analytic_solutions_h
#define mbshell_flow_analytic_solutions_h

#include <deal.II/base/function.h>

#include <mbshell/flow/boundary_motion.h>
#include <mbshell/flow/flow_parameters.h>

#include <cmath>
#include <optional>

namespace mbshell
{
  namespace flow
  {
    /**
     * A sphere pulsating as R(t) = 1 + a sin t in an incompressible liquid
     * (doc/flow.md). The velocity is the radial potential flow
     * u = R^2 R'/r^2 e_r whatever the viscosity; the pressure is
     *   p(r) = C + A/r - B/r^4,  A = R^2 R'' + 2 R R'^2,  B = R^4 R'^2 / 2,
     * with C = P_inf in the unbounded liquid. Truncated at R_inf with the
     * traction sigma.n = -P_far n, the same velocity holds and
     *   C = P_far - 4 R^2 R'/(Re R_inf^3) - A/R_inf + B/R_inf^4,
     * with P_far = P_inf (plain traction) or P_inf + A/R_inf (the potential
     * correction, since dQ/dt/(4 pi) = A).
     */
    class PulsatingSphere : public PrescribedMotion
    {
    public:
      PulsatingSphere(const double amplitude)
        : a(amplitude)
      {
      }
      double
      R(const double t) const
      {
        return 1. + a * std::sin(t);
      }
      double
      R_dot(const double t) const
      {
        return a * std::cos(t);
      }
      double
      R_ddot(const double t) const
      {
        return -a * std::sin(t);
      }
      dealii::Tensor<1, 2>
      displacement(const dealii::Point<2> &X, const double t) const override
      {
        return (R(t) - 1.) * X / X.norm();
      }

    private:
      const double a;
    };

    /// (u_x, u_z, p) of the pulsating sphere at one time.
    class PulsatingSphereSolution : public dealii::Function<2>
    {
    public:
      /// truncation: the far-field condition at R_inf, or none (the
      /// unbounded liquid).
      PulsatingSphereSolution(const PulsatingSphere                 &motion,
                              const double                           Re,
                              const double                           R_inf,
                              const double                           P_inf,
                              const std::optional<FarFieldCondition> truncation,
                              const double                           t);
      double
      value(const dealii::Point<2> &p,
            const unsigned int      component) const override;

    private:
      double R, R_dot, A, B, C;
    };

    /**
     * Stokes flow past a fixed sphere of radius 1 in the stream U e_z
     * (dimensionless viscosity 1/Re), (u_x, u_z, p):
     *   u_r =  U cos(theta) (1 - 3/(2r) + 1/(2r^3)),
     *   u_t = -U sin(theta) (1 - 3/(4r) - 1/(4r^3)),
     *   p   = -(3 U / (2 Re)) cos(theta) / r^2.
     * Its force on the sphere: F_V = 4 pi U / Re, F_P = 2 pi U / Re.
     */
    class StokesFlowPastSphere : public dealii::Function<2>
    {
    public:
      StokesFlowPastSphere(const double U, const double Re)
        : dealii::Function<2>(3)
        , U(U)
        , Re(Re)
      {
      }
      double
      value(const dealii::Point<2> &p,
            const unsigned int      component) const override;

    private:
      const double U, Re;
    };
  } // namespace flow
} // namespace mbshell

#endif
