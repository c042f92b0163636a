#ifndef mbshell_flow_interface_coupling_h
#define mbshell_flow_interface_coupling_h

#include <deal.II/base/point.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <utility>
#include <vector>

namespace mbshell
{
  namespace flow
  {
    /**
     * Unknowns Y appended to the flow system after the fluid dofs (the
     * coupled bubble's shell), tied to the liquid by no-slip at the
     * interface velocity nodes (doc/coupling.md):
     *   u_c(node) = sum_j w_j dY_j/dt,
     * dY/dt the BDF derivative of Y, w the weights below. The flow solver
     * imposes this as an affine constraint, so the reaction of its
     * interface rows (the discrete traction, the Lagrange multiplier of the
     * constraint) enters the extra rows as G^T r; the extra equations of
     * the coupling itself come from extra_residual. Y is replicated on every
     * rank.
     */
    class InterfaceCoupling
    {
    public:
      virtual ~InterfaceCoupling() = default;

      virtual unsigned int
      n_extra() const = 0;

      /// The weights (j, w_j) of the velocity component c (0: x, 1: z) at
      /// the interface node with reference position X (unit sphere).
      virtual std::vector<std::pair<unsigned int, double>>
      interface_weights(const dealii::Point<2> &X,
                        const unsigned int      component) const = 0;

      /// The bubble volume of Y and, if not null, its gradient (for the
      /// potential-flow far-field correction, which depends on d2V/dt2).
      virtual double
      volume(const dealii::Vector<double> &Y,
             dealii::Vector<double>       *gradient) const = 0;

      /**
       * The extra equations E(Y, dY/dt) = 0 without the liquid's traction,
       * as virtual work of the whole surface of revolution (the factor 2 pi
       * included): the flow solver adds 2 pi G^T r. Derivatives by Y and
       * dY/dt if the pointers are not null (all outputs overwritten).
       * The liquid's pressure unknown is p - ambient_pressure
       * (FlowStepData::pressure_gauge): the uniform ambient_pressure on the
       * interface is part of E.
       */
      virtual void
      extra_residual(const dealii::Vector<double> &Y,
                     const dealii::Vector<double> &Ydot,
                     const double                  ambient_pressure,
                     dealii::Vector<double>       &E,
                     dealii::FullMatrix<double>   *dE_dY,
                     dealii::FullMatrix<double>   *dE_dYdot) const = 0;

      /// Whether admissible_step() can be below 1.
      virtual bool
      bounds_steps() const
      {
        return false;
      }
      /// The largest fraction in [0, 1] of a Newton update dY from Y that
      /// the coupling admits (a shell that may not pass through itself);
      /// the flow solver scales the whole update by it.
      virtual double
      admissible_step(const dealii::Vector<double> & /*Y*/,
                      const dealii::Vector<double> & /*dY*/) const
      {
        return 1.;
      }
    };
  } // namespace flow
} // namespace mbshell

#endif
