#ifndef mbshell_flow_shell_coupling_h
#define mbshell_flow_shell_coupling_h

#include <deal.II/base/tensor.h>

#include <mbshell/flow/boundary_motion.h>
#include <mbshell/flow/interface_coupling.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/shell/shell_model.h>

namespace mbshell
{
  namespace flow
  {
    /**
     * The B-spline shell and its gas core as the coupling unknowns of the
     * flow (doc/coupling.md). The fluid interface node at polar angle theta
     * of the reference mesh (the unit sphere) is the material point
     * xi(theta) of the shell, the inverse of the labelling of the reference
     * shape; its velocity is the shell's, sum_j B_j(xi) dq_j/dt. The
     * shell's equations are the static code's virtual work (membrane,
     * bending, surface tension: ShellModel::internal_residual) plus the
     * viscous membrane (ShellModel::viscous_residual) minus the gas load
     * (P_G - P_a) dV/dq, P_G = P_G0 (V0/V)^gamma, P_a the ambient pressure
     * that the liquid's pressure unknown is measured from.
     */
    class ShellCoupling : public InterfaceCoupling
    {
    public:
      ShellCoupling(const shell::ShellModel               &model,
                    const shell::ReferenceShapeParameters &labels,
                    const double                           P_G0,
                    const double                           gamma);

      unsigned int
      n_extra() const override
      {
        return model.n_dofs();
      }

      std::vector<std::pair<unsigned int, double>>
      interface_weights(const dealii::Point<2> &X,
                        const unsigned int      component) const override;

      double
      volume(const dealii::Vector<double> &q,
             dealii::Vector<double>       *gradient) const override;

      void
      extra_residual(const dealii::Vector<double> &q,
                     const dealii::Vector<double> &qdot,
                     const double                  ambient_pressure,
                     dealii::Vector<double>       &E,
                     dealii::FullMatrix<double>   *dE_dq,
                     dealii::FullMatrix<double>   *dE_dqdot) const override;

      /// With a contact barrier: ShellModel::admissible_step.
      bool
      bounds_steps() const override
      {
        return model.contact() != nullptr;
      }
      double
      admissible_step(const dealii::Vector<double> &q,
                      const dealii::Vector<double> &dq) const override
      {
        return model.admissible_step(q, dq);
      }

      /// Displacement of the interface node with reference position X
      /// (unit sphere) when the shell is at q.
      dealii::Tensor<1, 2>
      interface_displacement(const dealii::Vector<double> &q,
                             const dealii::Point<2>       &X) const;

      double
      gas_pressure(const dealii::Vector<double> &q) const;

      const shell::ShellModel &
      shell() const
      {
        return model;
      }

    private:
      double
      label(const dealii::Point<2> &X) const;

      const shell::ShellModel              &model;
      const shell::ReferenceShapeParameters labels;
      const double                          P_G0;
      const double                          gamma;
    };

    /**
     * The boundary of the coupled bubble: the shell curve of the coupling
     * unknowns (the reference mesh's interface node at angle theta sits at
     * the material point xi(theta)), and the mesh translated with the
     * volume centroid so that the bubble can swim many radii.
     */
    class ShellMotion : public SolutionFollowingMotion
    {
    public:
      ShellMotion(const ShellCoupling          &coupling,
                  const dealii::Vector<double> &q0)
        : coupling(coupling)
        , z0(coupling.shell().centroid_z(q0))
      {
      }
      dealii::Tensor<1, 2>
      displacement(const dealii::Vector<double> &q,
                   const dealii::Point<2>       &X) const override
      {
        return coupling.interface_displacement(q, X);
      }
      double
      shift(const dealii::Vector<double> &q) const override
      {
        return coupling.shell().centroid_z(q) - z0;
      }
      /// The interface is the B-spline curve of the coefficients q.
      bool
      affine() const override
      {
        return true;
      }

    private:
      const ShellCoupling &coupling;
      const double         z0;
    };
  } // namespace flow
} // namespace mbshell

#endif
