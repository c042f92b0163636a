#include <mbshell/core/exceptions.h>
#include <mbshell/flow/analytic_solutions.h>

#include <cmath>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    PulsatingSphereSolution::PulsatingSphereSolution(
      const PulsatingSphere                 &m,
      const double                           Re,
      const double                           R_inf,
      const double                           P_inf,
      const std::optional<FarFieldCondition> truncation,
      const double                           t)
      : Function<2>(3)
      , R(m.R(t))
      , R_dot(m.R_dot(t))
      , A(R * R * m.R_ddot(t) + 2. * R * R_dot * R_dot)
      , B(std::pow(R, 4) * R_dot * R_dot / 2.)
    {
      if (!truncation)
        C = P_inf;
      else
        {
          const double P_far =
            P_inf + (*truncation == FarFieldCondition::potential_correction ?
                       A / R_inf :
                       0.);
          C = P_far - 4. * R * R * R_dot / (Re * std::pow(R_inf, 3)) -
              A / R_inf + B / std::pow(R_inf, 4);
        }
    }

    double
    PulsatingSphereSolution::value(const Point<2>    &p,
                                   const unsigned int c) const
    {
      const double r = p.norm();
      if (c == 2)
        return C + A / r - B / std::pow(r, 4);
      return R * R * R_dot / (r * r) * p[c] / r;
    }

    double
    StokesFlowPastSphere::value(const Point<2> &p, const unsigned int c) const
    {
      const double r = p.norm(), cos_t = p[1] / r, sin_t = p[0] / r;
      if (c == 2)
        return -1.5 * U / Re * cos_t / (r * r);
      const double u_r = U * cos_t * (1. - 1.5 / r + 0.5 / std::pow(r, 3));
      const double u_t = -U * sin_t * (1. - 0.75 / r - 0.25 / std::pow(r, 3));
      // e_r = (sin, cos), e_theta = (cos, -sin) in (x, z).
      return c == 0 ? u_r * sin_t + u_t * cos_t : u_r * cos_t - u_t * sin_t;
    }
  } // namespace flow
} // namespace mbshell
