#ifndef mbshell_flow_mesh_motion_h
#define mbshell_flow_mesh_motion_h

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_cache.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/boundary_motion.h>
#include <mbshell/flow/flow_parameters.h>

#include <functional>
#include <memory>
#include <vector>

class Epetra_BlockMap;
class Epetra_Vector;

namespace mbshell
{
  namespace flow
  {
    class DirectFactorisation;
    struct ReferenceCells;

    /// Shape measures of the deformed mesh.
    struct MeshQuality
    {
      /// min over cells and Gauss-Lobatto points of det(dx/dX): 1 for the
      /// reference mesh, 0 when a cell folds.
      double min_jacobian_ratio = 1.;
      /// max over cells and Gauss-Lobatto points of s_max / s_min, the
      /// singular values of the map from the unit square to the deformed
      /// cell (1 for a square cell).
      double max_aspect_ratio = 1.;
      /// The same for the map dx/dX from the reference cell: 1 where the
      /// motion is locally conformal, whatever the reference aspect ratio.
      double max_distortion = 1.;
    };

    /**
     * The ALE mesh, the interface of its two motions (LaplaceMotion,
     * WinslowMotion; make_mesh_motion picks one by Flow/Mesh motion): a Q2
     * displacement field d on the reference mesh, the
     * deformed domain being x = X + d (MappingQEulerian). d is prescribed
     * on the interface, d = (0, shift) on the outer sphere (the whole mesh
     * follows the bubble's translation rigidly), d_x = 0 on the axis (d_z
     * slides). Both motions weight the cells by kappa = |K_ref|^-stiffening,
     * so that the small cells at the interface deform least.
     *
     * The base class holds what both use: the dofs, the boundary data,
     * the Laplace extension (the Winslow motion starts from it and corrects
     * with it), the followed motion and its column extensions, the
     * mapping, volume and quality; a motion adds how it moves to new
     * boundary data (move_to) and how it corrects a small change.
     *
     * laplace: div(kappa grad d) = 0. The matrix does not change: it is
     * factorised once. A linear extension can fold cells when the interface
     * deforms strongly over short distances (a deep, narrow bowl).
     *
     * winslow: d minimises sum_K kappa_K int_K W(I + grad d) dX, W the
     * Winslow functional (flow/winslow.h): cells keep their reference
     * shape as well as the boundary allows, and det F -> 0 costs an
     * infinite energy. Newton with a backtracking line search that keeps
     * det F > 0 at every quadrature point, from the previous displacement
     * plus the Laplace extension of the change of the boundary data; the
     * Hessian's factorisation is reused while it contracts (modified
     * Newton). A boundary change whose Laplace guess would fold a cell is
     * applied in load steps.
     */
    class MeshMotion
    {
    public:
      virtual ~MeshMotion();

      /// The displacement of the interface point with reference position X.
      using InterfaceDisplacement =
        std::function<dealii::Tensor<1, 2>(const dealii::Point<2> &X)>;

      /// Solve for the displacement with the given interface displacement
      /// and shift in z. Throws SolverFailure if the Winslow iteration fails.
      void
      update(const InterfaceDisplacement &interface_displacement,
             const double                 shift_z);

      /// From now on the interface follows motion, whose coefficients Y
      /// (the coupled bubble's shell, n_coefficients of them) update(Y)
      /// and correct(Y) take. If the motion is affine in Y, the Laplace
      /// extensions of g(0, .), of each column g(e_j, .) - g(0, .) and of a
      /// unit shift are computed here (n_coefficients + 2 solves): a
      /// correction, and for laplace every update, is then a combination of
      /// them instead of a boundary interpolation and a solve.
      void
      follow(const SolutionFollowingMotion &motion,
             const unsigned int             n_coefficients);

      /// update() for the interface of the followed motion at Y.
      virtual void
      update(const dealii::Vector<double> &Y);

      /// A small change of the followed interface (a Newton correction
      /// within a time step): the current displacement plus the Laplace
      /// extension of the change of the boundary data, without a Winslow
      /// solve. The cells keep the shapes of the last solve up to the size
      /// of the change; the caller checks min_jacobian_ratio(). For
      /// laplace the same as update(Y).
      virtual void
      correct(const dealii::Vector<double> &Y) = 0;

      virtual MeshMotionType
      motion_type() const = 0;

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
      /// Set the displacement directly (e.g. from a saved level); its
      /// boundary data are then unknown to correct().
      void
      set_displacement(const dealii::TrilinosWrappers::MPI::Vector &d);
      /// Owned-only vector layout, for history storage.
      dealii::TrilinosWrappers::MPI::Vector
      new_vector() const;

      const dealii::Mapping<2> &
      mapping() const
      {
        return *moved;
      }
      const dealii::Mapping<2> &
      reference_mapping() const
      {
        return reference;
      }

      /// Volume enclosed by the deformed interface (3D, from its faces).
      double
      enclosed_volume() const;

      /// min det(dx/dX) (MeshQuality::min_jacobian_ratio).
      double
      min_jacobian_ratio() const;

      MeshQuality
      quality() const;

      /// Newton iterations and Hessian factorisations of the Winslow
      /// motion so far (0 for laplace).
      virtual unsigned int
      newton_iterations() const
      {
        return 0;
      }
      virtual unsigned int
      factorisations() const
      {
        return 0;
      }
      /// Winslow solves (update()) and corrections (correct()) so far.
      unsigned int
      solves() const
      {
        return total_solves;
      }
      unsigned int
      corrections() const
      {
        return total_corrections;
      }

    protected:
      MeshMotion(const dealii::parallel::distributed::Triangulation<2> &tria,
                 const double       stiffening,
                 const std::string &direct_solver);

      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      /// Move the mesh to the boundary data of c.
      virtual void
      move_to(const dealii::AffineConstraints<double> &c) = 0;

      /// The displacement's boundary data are those of the followed motion
      /// at Y with the given shift (until set_displacement()).
      void
      remember_boundary(const dealii::Vector<double> &Y, const double shift);
      /// d_owned = the Laplace extension of the boundary data of c.
      void
      harmonic_extension(const dealii::AffineConstraints<double> &c,
                         Vector &d_owned) const;
      /// The constraints of the boundary data: the interface displacement,
      /// the rigid shift of the outer sphere, d_x = 0 on the axis.
      dealii::AffineConstraints<double>
      boundary_data(const InterfaceDisplacement &interface_displacement,
                    const double                 shift_z) const;
      /// The boundary data of c, moved from those of d_start by the
      /// fraction s, minus those of current: the data of the Laplace
      /// extension that takes current there.
      dealii::AffineConstraints<double>
      boundary_increment(const dealii::AffineConstraints<double> &c,
                         const Vector                            &d_start,
                         const double                             s,
                         const Vector &current) const;

      const dealii::parallel::distributed::Triangulation<2> &tria;
      MPI_Comm                                               comm;
      const double                                           stiffening;
      const std::string                                      direct_solver;
      dealii::FESystem<2>                                    fe;
      dealii::DoFHandler<2>                                  dofs;
      dealii::MappingQ<2>                                    reference;
      dealii::IndexSet                                       owned, relevant;
      std::unique_ptr<ReferenceCells>                        cells;
      dealii::AffineConstraints<double>                      homogeneous;
      dealii::DynamicSparsityPattern                         sparsity;
      dealii::TrilinosWrappers::SparseMatrix                 matrix;
      /// The Laplace matrix's factorisation (once).
      std::unique_ptr<DirectFactorisation> laplace_factors;
      unsigned int total_solves = 0, total_corrections = 0;
      /// The followed motion (nullptr: none) and, if it is affine, the
      /// Laplace extensions of its offset g(0, .), of its columns and of a
      /// unit shift (owned vectors).
      const SolutionFollowingMotion *following = nullptr;
      Vector                         offset_extension, shift_extension;
      std::vector<Vector>            column_extensions;
      /// The coefficients and shift whose boundary data the displacement
      /// holds, if known.
      bool                                  boundary_known = false;
      dealii::Vector<double>                boundary_Y;
      double                                boundary_shift = 0.;
      dealii::TrilinosWrappers::MPI::Vector displacement_ghosted;

    private:
      /// The mapping of the moved mesh: its Q2 support points are the
      /// curved reference's (X_curved, the Q2 interpolation of the polar
      /// manifold) plus d, cached once per displacement (a MappingQEulerian
      /// read its vector through global indices at every FEValues::reinit).
      void
      refresh_mapping();
      /// The ghosted displacement by the local indices below (checked to
      /// be the layout they refer to).
      const Epetra_Vector &
      local_displacement() const;
      std::unique_ptr<dealii::MappingQCache<2>> moved;
      /// Per active cell (active_cell_index() * support points + k): X_curved
      /// of its support point k, and the local indices in
      /// displacement_ghosted of that point's x and y displacement (-1 on
      /// artificial cells).
      std::vector<dealii::Point<2>> support_reference;
      std::vector<int>              support_local_indices;
      /// The layout those local indices refer to.
      std::unique_ptr<Epetra_BlockMap> support_map;
    };

    /// The mesh motion of the given type (Flow/Mesh motion).
    std::unique_ptr<MeshMotion>
    make_mesh_motion(
      const dealii::parallel::distributed::Triangulation<2> &tria,
      const MeshMotionType type              = MeshMotionType::laplace,
      const double         stiffening        = 1.,
      const std::string   &direct_solver     = "Amesos_Klu",
      const double         winslow_tolerance = 1e-10);
  } // namespace flow
} // namespace mbshell

#endif
