#ifndef mbshell_flow_mesh_motion_h
#define mbshell_flow_mesh_motion_h

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

namespace mbshell
{
  namespace flow
  {
    /**
     * The ALE mesh: a Q2 displacement field d on the reference mesh, the
     * deformed domain being x = X + d (MappingQEulerian), obtained from the
     * interface displacement by a Jacobian-stiffened Laplace problem
     *   div(kappa grad d) = 0,  kappa = |K_ref|^-1 per cell,
     * so that the small cells at the interface move nearly rigidly and the
     * large ones absorb the deformation. d is prescribed on the interface,
     * d = (0, shift) on the outer sphere (the whole mesh follows the
     * bubble's translation rigidly), d_x = 0 on the axis (d_z slides). The
     * matrix does not change: it is factorised once.
     *
     * Limits: a harmonic extension can fold cells when the interface
     * deformation is large compared with the first cells' thickness over
     * short distances (a deep, narrow bowl); min_jacobian_ratio() is the
     * monitor that stops a run before that happens.
     */
    class MeshMotion
    {
    public:
      MeshMotion(const dealii::parallel::distributed::Triangulation<2> &tria,
                 const std::string &direct_solver = "Amesos_Klu");

      /// Solve for the displacement with the given interface displacement
      /// (a 2-component function of the reference point) and shift in z.
      void
      update(const dealii::Function<2> &interface_displacement,
             const double               shift_z);

      const dealii::DoFHandler<2> &
      dof_handler() const
      {
        return dofs;
      }
      /// Ghosted displacement from the curved reference mesh.
      const dealii::TrilinosWrappers::MPI::Vector &
      displacement() const
      {
        return displacement_ghosted;
      }
      /// Set the displacement directly (e.g. from a saved level).
      void
      set_displacement(const dealii::TrilinosWrappers::MPI::Vector &d);
      /// Owned-only vector layout, for history storage.
      dealii::TrilinosWrappers::MPI::Vector
      new_vector() const;

      const dealii::Mapping<2> &
      mapping() const
      {
        return *eulerian;
      }
      const dealii::Mapping<2> &
      reference_mapping() const
      {
        return reference;
      }

      /// Volume enclosed by the deformed interface (3D, from its faces).
      double
      enclosed_volume() const;

      /// min over cells and Gauss-Lobatto points of det(dx/dX): 1 for the
      /// reference mesh, 0 when a cell folds.
      double
      min_jacobian_ratio() const;

    private:
      const dealii::parallel::distributed::Triangulation<2>  &tria;
      MPI_Comm                                                comm;
      dealii::FESystem<2>                                     fe;
      dealii::DoFHandler<2>                                   dofs;
      dealii::MappingQ<2>                                     reference;
      dealii::IndexSet                                        owned, relevant;
      dealii::TrilinosWrappers::SparseMatrix                  matrix;
      dealii::SolverControl                                   solver_control;
      std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> solver;
      dealii::TrilinosWrappers::MPI::Vector displacement_ghosted;
      /// MappingQEulerian adds its vector to the straight (Q1) cells: the
      /// mapping vector is d + (X_curved - X_Q1), X_curved the Q2
      /// interpolation of the polar manifold.
      dealii::TrilinosWrappers::MPI::Vector curvature_offset, mapping_vector;
      std::unique_ptr<
        dealii::MappingQEulerian<2, dealii::TrilinosWrappers::MPI::Vector>>
        eulerian;
    };
  } // namespace flow
} // namespace mbshell

#endif
