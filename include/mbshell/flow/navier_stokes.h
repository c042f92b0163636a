#ifndef mbshell_flow_navier_stokes_h
#define mbshell_flow_navier_stokes_h

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/flow_parameters.h>
#include <mbshell/flow/interface_coupling.h>
#include <mbshell/flow/linear_solvers.h>
#include <mbshell/flow/mesh_motion.h>

#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace dealii
{
  class TimerOutput;
} // namespace dealii

namespace mbshell
{
  namespace flow
  {
    class CellLocalIndices;

    /// Everything a time step of the flow needs from the integrator.
    struct FlowStepData
    {
      /// dy/dt(t_{n+1}) = bdf[0] y_{n+1} + sum_i bdf[i] old[i-1].
      std::vector<double>                                        bdf;
      std::vector<const dealii::TrilinosWrappers::MPI::Vector *> old; // ghosted
      /// Mesh velocity on the mesh-motion DoFHandler (ghosted).
      const dealii::TrilinosWrappers::MPI::Vector *mesh_velocity = nullptr;
      /// Pressure imposed through the traction on the outer sphere.
      double far_field_pressure = 0.;
      /// Coupled bubble: the far-field pressure is far_field_pressure +
      /// far_field_volume_weight V(Y), V the coupling's volume (the
      /// potential-flow correction at the current iterate, in the Jacobian).
      double far_field_volume_weight = 0.;
      /// The pressure unknown is p - pressure_gauge. A coupled bubble
      /// measures the liquid pressure from the far-field value, whose uniform
      /// part loads the interface with a closed-surface integral the coupling
      /// evaluates on its own geometry: the large ambient pressure then stays
      /// out of the fluid's lagged geometric Jacobian (doc/coupling.md).
      double pressure_gauge = 0.;
      /// If set: the velocity (u_x, u_z, unused p) prescribed on the outer
      /// sphere instead of the traction (verification problems).
      const dealii::Function<2> *far_field_velocity = nullptr;
      /// With far_field_velocity: impose it only where it flows in; the
      /// outflow part keeps the traction condition.
      bool far_field_inflow_only = false;
    };

    struct NewtonReport
    {
      bool         converged         = false;
      unsigned int iterations        = 0;
      unsigned int linear_iterations = 0;
      double       residual          = 0.;
    };

    /**
     * Axisymmetric incompressible Navier-Stokes on the moving mesh,
     * Taylor-Hood Q2/Q1 in the meridian half-plane (x, z), ALE in the
     * non-conservative form (the time derivative is taken at fixed mesh
     * nodes, the convective velocity is u - w). Weak form per unit
     * azimuthal angle (the factor 2 pi dropped; forces and fluxes are
     * reported for the whole bubble):
     *   int x [v.(du/dt + ((u-w).grad)u) + 2/Re D(u):D(v) - p div v]
     *   + int [2/Re u_x v_x / x - p v_x] + int_{R_inf} x P_far v.n = 0,
     *   int q (x div u + u_x) = 0,
     * D the symmetric gradient in the meridian plane, the hoop terms
     * written out. Boundary conditions: u = w on the interface (no slip with
     * the moving boundary), u_x = 0 on the axis, traction -P_far n on the
     * outer sphere with P_far = P_inf or P_inf + dQ/dt /(4 pi R_inf).
     *
     * In parts (as deal.II's step-57): the system set-up (dofs, sparsity,
     * block structure; navier_stokes.cc), the constraints of a step
     * (flow_constraints.cc), the local assembly kernel of cell, far-field
     * and coupling terms (flow_assembly.cc), the linear-solver strategy
     * (linear_solvers.h) and Newton (navier_stokes.cc). Forces, tractions
     * and error norms are functions of the const weak residual
     * (interface_postprocessing.h).
     */
    class AxisymmetricNavierStokes
    {
    public:
      /// With a coupling, its unknowns are appended after the fluid dofs
      /// and the interface velocity follows them (no slip).
      AxisymmetricNavierStokes(
        const dealii::parallel::distributed::Triangulation<2> &tria,
        const MeshMotion                                      &mesh,
        const FlowParameters                                  &parameters,
        const InterfaceCoupling *coupling = nullptr);
      ~AxisymmetricNavierStokes();

      /// Locally owned entries of the solution layout (fluid dofs, and the
      /// coupling's unknowns on the last rank).
      const dealii::IndexSet &
      owned_dofs() const
      {
        return owned;
      }
      /// Index of the first coupling unknown (= number of fluid dofs).
      dealii::types::global_dof_index
      extra_offset() const
      {
        return dofs.n_dofs();
      }
      /// The Newton update du (owned) from the ghosted solution scaled in
      /// place to what the coupling admits (InterfaceCoupling::
      /// admissible_step); returns the factor.
      double
      scale_to_admissible(const dealii::TrilinosWrappers::MPI::Vector &solution,
                          dealii::TrilinosWrappers::MPI::Vector &du) const;
      /// The coupling unknowns of a ghosted solution vector.
      dealii::Vector<double>
      extra_values(const dealii::TrilinosWrappers::MPI::Vector &v) const;
      /// Set the coupling unknowns of an owned vector (compresses it).
      void
      set_extra_values(const dealii::Vector<double>          &Y,
                       dealii::TrilinosWrappers::MPI::Vector &v) const;

      const dealii::DoFHandler<2> &
      dof_handler() const
      {
        return dofs;
      }
      /// The local indices of the locally owned cells' dofs in the layout
      /// of the flow vector v, so that cell values are read without a
      /// global-index lookup per entry; null if v has another layout
      /// (read it by global index then). Collective.
      const CellLocalIndices *
      cell_local_indices(const dealii::TrilinosWrappers::MPI::Vector &v) const;
      const MeshMotion &
      mesh_motion() const
      {
        return mesh;
      }
      MPI_Comm
      communicator() const
      {
        return comm;
      }
      /// The locally owned velocity dofs (the differential variables: the
      /// time-step error is measured on them only).
      const dealii::IndexSet &
      owned_velocity_dofs() const
      {
        return velocity_dofs;
      }
      /// Ghosted vector of the solution layout.
      dealii::TrilinosWrappers::MPI::Vector
      new_vector() const;

      /// Newton on the current mesh; solution is the initial guess and the
      /// result (ghosted). If given, update_geometry is called with the
      /// iterate before every assembly (the coupled bubble moves the mesh to
      /// the shell iterate there; the Jacobian omits that dependence, so
      /// the iteration converges linearly in the geometric part).
      NewtonReport
      solve(
        const FlowStepData                    &data,
        dealii::TrilinosWrappers::MPI::Vector &solution,
        const std::function<void(const dealii::TrilinosWrappers::MPI::Vector &)>
          &update_geometry = {});

      /// -R without constraints, owned, in the rows of the interface dofs:
      /// the reactions of the no-slip constraint (the discrete traction).
      /// Only the cells with a face on the interface are assembled (the
      /// other rows are incomplete): this runs after every step.
      dealii::TrilinosWrappers::MPI::Vector
      weak_residual(
        const FlowStepData                          &data,
        const dealii::TrilinosWrappers::MPI::Vector &solution) const;

      /// For the Jacobian's finite-difference test: minus_R = -R(u) with the
      /// homogeneous constraints of the last solve and, if Jv is given, the
      /// product of the assembled Jacobian with v (owned, zero on the
      /// constrained dofs). u is ghosted.
      void
      residual_and_jacobian_action(
        const FlowStepData                          &data,
        const dealii::TrilinosWrappers::MPI::Vector &u,
        const dealii::TrilinosWrappers::MPI::Vector &v,
        dealii::TrilinosWrappers::MPI::Vector       &minus_R,
        dealii::TrilinosWrappers::MPI::Vector       *Jv) const;
      /// Whether the dof is constrained in the last solve.
      bool
      is_constrained(const dealii::types::global_dof_index i) const
      {
        return homogeneous.is_constrained(i);
      }

      /// Time assembly and linear solves in these sections (if set).
      void
      set_timer(dealii::TimerOutput *t)
      {
        timer = t;
      }

      const FlowParameters &
      parameters() const
      {
        return prm;
      }

      /// Numeric factorisations of the Jacobian so far.
      unsigned int
      factorisations() const
      {
        return linear_solver->factorisations();
      }

    private:
      /// flow::relative_update of an update du to the owned iterate u over
      /// the velocity, the pressure and the coupling's unknowns.
      double
      relative_update(const dealii::TrilinosWrappers::MPI::Vector &du,
                      const dealii::TrilinosWrappers::MPI::Vector &u) const;
      /// The sparsity and index sets of the block preconditioner's
      /// matrices.
      void
      setup_block_matrices();
      void
      make_constraints(const FlowStepData &data);
      /// No slip of the interface velocity dof with the coupling unknowns.
      void
      add_interface_constraint(
        const FlowStepData                                &data,
        const dealii::types::global_dof_index              dof,
        const unsigned int                                 component,
        const dealii::DoFHandler<2>::active_cell_iterator &cell,
        const dealii::Point<2>                            &unit_point);
      /// Residual into rhs = -R with constraints c, and, if matrices is not
      /// null, the Jacobian (and the block matrices if they are set up);
      /// only over the cells at the interface if interface_cells_only.
      void
      assemble(const FlowStepData                          &data,
               const dealii::TrilinosWrappers::MPI::Vector &u,
               const dealii::AffineConstraints<double>     &c,
               dealii::TrilinosWrappers::MPI::Vector       &rhs,
               SystemMatrices                              *matrices,
               const bool interface_cells_only = false) const;
      /// Jacobian columns of the coupled far-field pressure (the volume
      /// term) in the rows of one far-field face.
      void
      add_far_field_volume_jacobian(
        const dealii::Vector<double>                       &load,
        const std::vector<dealii::types::global_dof_index> &indices,
        const double                                        weight,
        const dealii::Vector<double>                       &volume_gradient,
        dealii::TrilinosWrappers::SparseMatrix             &jacobian) const;
      /// The coupling's equations, scaled as the condensed interface rows
      /// (a0 / 2 pi), into the rows of the extra unknowns (owner rank).
      void
      add_extra_terms(const FlowStepData                          &data,
                      const dealii::TrilinosWrappers::MPI::Vector &u,
                      dealii::TrilinosWrappers::MPI::Vector       &rhs,
                      dealii::TrilinosWrappers::SparseMatrix *jacobian) const;
      /// The velocity block and the pressure mass/Laplace matrices of one
      /// cell, for the block preconditioner.
      void
      add_block_matrices(
        const dealii::FEValues<2>                          &fev,
        const dealii::FullMatrix<double>                   &A,
        const std::vector<dealii::types::global_dof_index> &indices,
        SystemMatrices                                     &m) const;

      const dealii::parallel::distributed::Triangulation<2> &tria;
      MPI_Comm                                               comm;
      const MeshMotion                                      &mesh;
      const FlowParameters                                   prm;
      const InterfaceCoupling                               *coupling;
      dealii::FESystem<2>                                    fe;
      dealii::DoFHandler<2>                                  dofs;
      dealii::IndexSet owned, relevant, velocity_dofs;
      /// The block of every owned entry in local order.
      enum : unsigned char
      {
        velocity_block,
        pressure_block,
        shell_block,
        n_blocks
      };
      std::vector<unsigned char> owned_block;
      /// With a coupling: its weights at each locally relevant interface
      /// velocity dof, and whether this rank owns the extra rows.
      std::map<dealii::types::global_dof_index,
               std::vector<std::pair<unsigned int, double>>>
           interface_weights;
      bool owns_extra = false;
      /// Pressure dofs on the outer sphere (owned cells), and the one
      /// pinned when the velocity is prescribed on the whole boundary.
      dealii::IndexSet                  far_field_pressure_dofs;
      dealii::types::global_dof_index   pinned_pressure_dof = 0;
      dealii::AffineConstraints<double> boundary_values, homogeneous;
      /// The homogeneous constraints of the velocity block (block solver):
      /// the interface no-slip rows, which refer to the coupling unknowns,
      /// as plain zero rows.
      dealii::AffineConstraints<double> velocity_block_constraints;
      SystemMatrices                    matrices;
      /// The local indices of the cells' dofs in the flow vectors and in
      /// the mesh vectors (built by the first assembly).
      mutable std::unique_ptr<CellLocalIndices> flow_indices, mesh_indices;
      /// Zero Dirichlet values of the pressure Laplacian on the traction
      /// (far-field) boundary, in shifted pressure indices.
      dealii::AffineConstraints<double>     pressure_laplace_constraints;
      std::unique_ptr<LinearSolverStrategy> linear_solver;
      /// The contraction of the last Newton iteration that measured one
      /// (1: none yet), for the first update's bound of the next step.
      double               carried_contraction = 1.;
      dealii::TimerOutput *timer               = nullptr;
    };
  } // namespace flow
} // namespace mbshell

#endif
