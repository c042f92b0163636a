#ifndef mbshell_flow_interface_postprocessing_h
#define mbshell_flow_interface_postprocessing_h

#include <deal.II/base/function.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/navier_stokes.h>

#include <array>
#include <vector>

namespace mbshell
{
  namespace flow
  {
    /// Forces on the bubble (3D, along z) and the volume flux out of it.
    struct InterfaceIntegrals
    {
      double F_P = 0., F_V = 0., Q = 0.;
    };

    /// Forces from the weak residual (total) and the pressure integral
    /// (F_P); F_V = total - F_P. Flux Q = dV/dt of the bubble.
    InterfaceIntegrals
    interface_integrals(const AxisymmetricNavierStokes              &ns,
                        const FlowStepData                          &data,
                        const dealii::TrilinosWrappers::MPI::Vector &solution);

    /// The liquid's traction on the bubble at the interface nodes: the
    /// reaction of each interface velocity node (the multiplier of the
    /// no-slip constraint) divided by the node's lumped x-weighted trace
    /// length, sigma.n_b with n_b out of the bubble (per unit area), the
    /// uniform pressure_gauge included. One entry (x, z, t_x, t_z) per node
    /// on this rank's cells, at its current position.
    std::vector<std::array<double, 4>>
    interface_tractions(const AxisymmetricNavierStokes              &ns,
                        const FlowStepData                          &data,
                        const dealii::TrilinosWrappers::MPI::Vector &solution);

    /// Errors against an exact solution (u_x, u_z, p) on the current mesh:
    /// x-weighted L2 norms over the domain (2 pi dropped) and the max of
    /// |p - p_exact| over the interface quadrature points.
    /**
     * The liquid's energy on the mesh (all with the factor 2 pi): the
     * kinetic energy 1/2 int |u|^2 dV, the viscous dissipation rate
     * 2/Re int (D(u):D(u) + (u_x/x)^2) dV of the weak form, and the
     * volume flux Q = dV/dt through the interface.
     */
    struct LiquidEnergy
    {
      double kinetic = 0., dissipation_rate = 0., Q = 0.;
    };
    LiquidEnergy
    liquid_energy(const AxisymmetricNavierStokes              &ns,
                  const dealii::TrilinosWrappers::MPI::Vector &solution);

    struct FlowErrors
    {
      double velocity_L2 = 0., pressure_L2 = 0., interface_pressure_max = 0.;
    };
    FlowErrors
    flow_errors(const AxisymmetricNavierStokes              &ns,
                const dealii::TrilinosWrappers::MPI::Vector &solution,
                const dealii::Function<2>                   &exact);

    /// Mean pressure on the interface (area weighted).
    double
    mean_interface_pressure(
      const AxisymmetricNavierStokes              &ns,
      const dealii::TrilinosWrappers::MPI::Vector &solution);
  } // namespace flow
} // namespace mbshell

#endif
