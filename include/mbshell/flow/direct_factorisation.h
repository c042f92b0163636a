#ifndef mbshell_flow_direct_factorisation_h
#define mbshell_flow_direct_factorisation_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>

class Amesos_BaseSolver;
class Epetra_LinearProblem;

namespace mbshell
{
  namespace flow
  {
    /**
     * A sparse direct factorisation (a Trilinos Amesos package: Amesos_Klu,
     * Amesos_Mumps; or UMFPACK, called directly, on one rank only) of a
     * matrix whose sparsity pattern does not change. The
     * symbolic analysis (ordering, elimination tree) is made once for the
     * matrix object; a refactorisation of the same object with new values
     * recomputes only the numeric factors. Amesos refers to the matrix
     * until the factorisation is destroyed: the matrix must outlive it.
     */
    class DirectFactorisation
    {
    public:
      explicit DirectFactorisation(const std::string &package);
      ~DirectFactorisation();

      /// Factorise A. The analysis is kept while A is the same object.
      void
      factorise(const dealii::TrilinosWrappers::SparseMatrix &A);
      bool
      exists() const
      {
        return factorised;
      }
      /// Forget the numeric factors (the next solve needs factorise()).
      void
      drop()
      {
        factorised = false;
      }
      /// x = A^-1 b with the last factors.
      void
      solve(dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b) const;
      /// Numeric factorisations and symbolic analyses so far.
      unsigned int
      factorisations() const
      {
        return n_factorisations;
      }
      unsigned int
      analyses() const
      {
        return n_analyses;
      }

    private:
      class Umfpack;
      const std::string                     package;
      std::unique_ptr<Umfpack>              umfpack;
      const void                           *analysed = nullptr;
      std::unique_ptr<Epetra_LinearProblem> problem;
      std::unique_ptr<Amesos_BaseSolver>    solver;
      bool                                  factorised       = false;
      unsigned int                          n_factorisations = 0;
      unsigned int                          n_analyses       = 0;
    };
  } // namespace flow
} // namespace mbshell

#endif
