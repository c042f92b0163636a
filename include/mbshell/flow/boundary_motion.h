#ifndef mbshell_flow_boundary_motion_h
#define mbshell_flow_boundary_motion_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/vector.h>

namespace mbshell
{
  namespace flow
  {
    /**
     * A motion of the bubble boundary given by the problem (verification
     * problems: a pulsating sphere, a rigid translation).
     */
    class PrescribedMotion
    {
    public:
      virtual ~PrescribedMotion() = default;
      /// Displacement at time t of the interface point whose reference
      /// position is X (on the unit sphere).
      virtual dealii::Tensor<1, 2>
      displacement(const dealii::Point<2> &X, const double t) const = 0;
      /// Rigid translation of the whole mesh along z at time t (the mesh
      /// follows the bubble; the outer sphere moves with it).
      virtual double
      shift(const double /*t*/) const
      {
        return 0.;
      }
    };

    /**
     * A boundary that is part of the solution: the interface sits where
     * the coupling unknowns Y (the coupled bubble's shell) put it. The
     * integrator keeps Y; the motion only maps it to the interface.
     */
    class SolutionFollowingMotion
    {
    public:
      virtual ~SolutionFollowingMotion() = default;
      /// Displacement of the interface point with reference position X.
      virtual dealii::Tensor<1, 2>
      displacement(const dealii::Vector<double> &Y,
                   const dealii::Point<2>       &X) const = 0;
      /// Rigid translation of the whole mesh along z.
      virtual double
      shift(const dealii::Vector<double> &Y) const = 0;
      /// Whether displacement(Y, X) is affine in Y. The mesh motion then
      /// extends each of its columns once (MeshMotion::follow).
      virtual bool
      affine() const
      {
        return false;
      }
    };
  } // namespace flow
} // namespace mbshell

#endif
