#ifndef mbshell_flow_winslow_minimiser_h
#define mbshell_flow_winslow_minimiser_h

#include <deal.II/base/index_set.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>

namespace mbshell
{
  namespace flow
  {
    class DirectFactorisation;
    struct ReferenceCells;

    /**
     * The Winslow mesh of MeshMotion for fixed boundary data: d minimises
     * sum_K kappa_K int_K W(I + grad d) dX (flow/winslow.h) by Newton with
     * a backtracking (Armijo) line search on the energy, which is infinite
     * where a quadrature or Gauss-Lobatto point folds. The Hessian's
     * factorisation is kept while the iteration contracts (modified
     * Newton) and refreshed when a step has to be shortened or contracts
     * slowly; its analysis is kept for good.
     */
    class WinslowMinimiser
    {
    public:
      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      WinslowMinimiser(const ReferenceCells                    &cells,
                       const dealii::AffineConstraints<double> &homogeneous,
                       const dealii::IndexSet                  &owned,
                       const dealii::IndexSet                  &relevant,
                       const dealii::DynamicSparsityPattern    &dsp,
                       MPI_Comm                                 comm,
                       const std::string                       &direct_solver,
                       const double                             tolerance);
      ~WinslowMinimiser();

      /// Newton from d_owned (a valid mesh with the boundary data) until
      /// the update's max-norm is below the tolerance (units of R0); false
      /// if the line search or the iteration count fails.
      bool
      minimise(Vector &d_owned);

      unsigned int
      newton_iterations() const
      {
        return total_newton_iterations;
      }
      unsigned int
      factorisations() const
      {
        return total_factorisations;
      }

    private:
      /// Residual (and, if matrix, the Hessian) at d (ghosted).
      void
      assemble(const Vector &d, Vector &residual, const bool matrix);
      /// The functional at d (ghosted); infinite if a point folds.
      double
      energy(const Vector &d) const;

      const ReferenceCells                    &cells;
      const dealii::AffineConstraints<double> &homogeneous;
      const dealii::IndexSet                   owned, relevant;
      MPI_Comm                                 comm;
      const double                             tolerance;
      dealii::TrilinosWrappers::SparseMatrix   hessian;
      std::unique_ptr<DirectFactorisation>     hessian_factors;
      bool                                     hessian_current = false;
      unsigned int total_newton_iterations = 0, total_factorisations = 0;
    };
  } // namespace flow
} // namespace mbshell

#endif
