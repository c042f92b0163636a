#ifndef mbshell_flow_block_preconditioner_h
#define mbshell_flow_block_preconditioner_h

#include <deal.II/base/index_set.h>
#include <deal.II/lac/lapack_full_matrix.h>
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
        const double                                  nu,
        const double                                  a0,
        const std::vector<std::vector<bool>>         &velocity_modes);

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const;

    private:
      const dealii::TrilinosWrappers::SparseMatrix &J;
      const double                                  nu, a0;
      dealii::IndexSet                              owned_u, owned_p;
      dealii::TrilinosWrappers::PreconditionAMG     amg_A, amg_K;
      dealii::TrilinosWrappers::MPI::Vector         inverse_mass_diagonal;
      /// Work vectors of vmult.
      mutable dealii::TrilinosWrappers::MPI::Vector r_u, y_u, r_p, y_p, k, z,
        Jz;
    };

    /**
     * The block preconditioner of the coupled Jacobian
     *   J = [F C; D S]
     * (F the liquid's Taylor-Hood block, S the dense block of the n_extra
     * coupling unknowns, C and D their couplings): block LU with P_f, the
     * liquid preconditioner above, in place of F^-1,
     *   w = P_f r_f,  y_e = S~^-1 (r_e - D w),  y_f = w - Z y_e,
     * with Z = P_f C and the shell's Schur complement S~ = S - D Z, a dense
     * matrix of order n_extra built once (n_extra applications of P_f).
     * The liquid's load on the shell (its added mass) is in S~, so GMRES
     * sees the shell as it is coupled, not as if it were alone. Without
     * coupling unknowns (n_extra = 0) it is P_f.
     */
    class CoupledBlockPreconditioner
    {
    public:
      CoupledBlockPreconditioner(
        const dealii::TrilinosWrappers::SparseMatrix &J,
        std::unique_ptr<BlockSchurPreconditioner>     fluid,
        const unsigned int                            n_extra);
      ~CoupledBlockPreconditioner();

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const;

    private:
      const dealii::TrilinosWrappers::SparseMatrix   &J;
      const std::unique_ptr<BlockSchurPreconditioner> fluid;
      const unsigned int                              n_extra;
      /// Owned entries of the liquid (the coupling unknowns follow them on
      /// the rank that owns these).
      std::size_t n_owned_fluid = 0;
      bool        owns_extra    = false;
      /// Z = P_f C, column by column, and the LU factors of S~ (on every
      /// rank).
      std::vector<dealii::TrilinosWrappers::MPI::Vector> Z;
      std::unique_ptr<dealii::LAPACKFullMatrix<double>>  schur;
      mutable dealii::TrilinosWrappers::MPI::Vector      w, Jw;
    };
  } // namespace flow
} // namespace mbshell

#endif
