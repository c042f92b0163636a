#ifndef mbshell_flow_block_preconditioner_h
#define mbshell_flow_block_preconditioner_h

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace mbshell
{
  namespace flow
  {
    /**
     * Block upper-triangular preconditioner of the Taylor-Hood saddle-point
     * Jacobian J = [A B^T; B 0] (velocity dofs first, then pressure):
     *   y_p = -(nu M_p^-1 + a0 K_p^-1) r_p,  y_u = A^-1 (r_u - B^T y_p),
     * the Cahouet-Chabard approximation of the inverse Schur complement
     * (M_p, K_p the x-weighted pressure mass and Laplace matrices; K_p is
     * regularised by a small multiple of M_p), one AMG V-cycle for A and for
     * K_p, the lumped diagonal of M_p. B^T y_p is taken from J itself.
     * The AMG of the velocity block is given its near null space (a
     * constant per velocity component): without it ML treats the vector
     * field as one scalar and GMRES needs several times more iterations.
     */
    class BlockSchurPreconditioner
    {
    public:
      BlockSchurPreconditioner(
        const dealii::TrilinosWrappers::SparseMatrix &J,
        const dealii::TrilinosWrappers::SparseMatrix &A,
        const dealii::TrilinosWrappers::SparseMatrix &M_p,
        const dealii::TrilinosWrappers::SparseMatrix &K_p,
        const unsigned int                            n_velocity,
        const double                                  nu,
        const double                                  a0,
        const std::vector<std::vector<bool>>         &velocity_modes);

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const;

    private:
      const dealii::TrilinosWrappers::SparseMatrix &J;
      const unsigned int                            n_u;
      const double                                  nu, a0;
      dealii::IndexSet                              owned_u, owned_p;
      dealii::TrilinosWrappers::PreconditionAMG     amg_A, amg_K;
      dealii::TrilinosWrappers::MPI::Vector         inverse_mass_diagonal;
    };
  } // namespace flow
} // namespace mbshell

#endif
