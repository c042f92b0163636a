#ifndef mbshell_flow_far_field_h
#define mbshell_flow_far_field_h

#include <mbshell/flow/flow_parameters.h>

#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace mbshell
{
  namespace flow
  {
    /// The pressure imposed on the outer sphere at one time level.
    struct FarFieldPressure
    {
      /// P_far without the newest volume if volume_weight is set.
      double pressure = 0.;
      /// P_far = pressure + volume_weight V(Y) when the newest volume is an
      /// unknown of the Newton iteration (the coupled bubble).
      double volume_weight = 0.;
    };

    /**
     * The far-field condition on the outer sphere of radius R_inf: the
     * traction -P_inf n, or with the potential-flow correction
     *   P_far = P_inf + (d^2 V/dt^2) / (4 pi R_inf),
     * d^2V/dt^2 from the bubble volumes of the time levels (Q = dV/dt).
     */
    class FarField
    {
    public:
      FarField(const FarFieldCondition condition, const double outer_radius);

      /**
       * P_far at a new level: P_inf there, the weights w of d^2/dt^2 at the
       * new level (w[0] for the new volume, w[i] for old_volumes[i-1],
       * newest first; empty: too few levels, no correction). With
       * volume_is_unknown the new volume's part is returned as the weight
       * w[0] / (4 pi R_inf); otherwise V1 is used.
       */
      FarFieldPressure
      pressure(const double               P_inf,
               const std::vector<double> &w,
               const std::vector<double> &old_volumes,
               const bool                 volume_is_unknown,
               const double               V1) const;

      FarFieldCondition
      condition() const
      {
        return type;
      }
      double
      outer_radius() const
      {
        return R_inf;
      }

    private:
      const FarFieldCondition type;
      const double            R_inf;
    };

    /// The largest distance of a far-field boundary vertex from the origin.
    double
    outer_radius(const dealii::Triangulation<2, 2> &tria);
  } // namespace flow
} // namespace mbshell

#endif
