#include <mbshell/core/exceptions.h>
#include <mbshell/flow/direct_factorisation.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>
#include <suitesparse/umfpack.h>

#include <string>
#include <vector>

namespace mbshell
{
  namespace flow
  {
    /**
     * UMFPACK, called directly so that the symbolic analysis is kept across
     * refactorisations (deal.II's SparseDirectUMFPACK repeats it). The
     * matrix is copied into UMFPACK's column arrays; the pattern is that of
     * a finite element matrix, structurally symmetric, so the symmetric
     * strategy (an ordering of A + A^T) applies.
     */
    class DirectFactorisation::Umfpack
    {
    public:
      explicit Umfpack(const Epetra_CrsMatrix &A)
      {
        AssertThrow(A.Comm().NumProc() == 1,
                    dealii::ExcMessage(
                      "UMFPACK (Flow/Direct solver or Flow/Mesh direct "
                      "solver) factorises on one rank only, and this run "
                      "has " +
                      std::to_string(A.Comm().NumProc()) +
                      ": choose Amesos_Mumps for a parallel run"));
        AssertThrow(A.RowMap().LinearMap() && A.RowMap().MinMyGID() == 0,
                    dealii::ExcMessage("UMFPACK: the rows must be 0..n-1"));
        umfpack_di_defaults(control);
        control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
        control[UMFPACK_IRSTEP]   = 0; // the Newton iteration refines
        int    *row_starts, *columns;
        double *values;
        A.ExtractCrsDataPointers(row_starts, columns, values);
        const int n = A.NumMyRows(), nnz = row_starts[n];
        // Column arrays by counting, each column in ascending row order:
        // its entry q holds A's row-array entry source[q].
        starts.assign(n + 1, 0);
        for (int p = 0; p < nnz; ++p)
          ++starts[A.ColMap().GID(columns[p]) + 1];
        for (int j = 0; j < n; ++j)
          starts[j + 1] += starts[j];
        std::vector<int> next(starts.begin(), starts.end() - 1);
        rows.resize(nnz);
        source.resize(nnz);
        for (int i = 0; i < n; ++i)
          for (int p = row_starts[i]; p < row_starts[i + 1]; ++p)
            {
              const int q = next[A.ColMap().GID(columns[p])]++;
              rows[q]     = i;
              source[q]   = p;
            }
        column_values.resize(nnz);
        gather(A);
        if (umfpack_di_symbolic(n,
                                n,
                                starts.data(),
                                rows.data(),
                                column_values.data(),
                                &symbolic,
                                control,
                                nullptr) != UMFPACK_OK)
          throw SolverFailure("the symbolic factorisation (UMFPACK) failed");
      }

      ~Umfpack()
      {
        umfpack_di_free_numeric(&numeric);
        umfpack_di_free_symbolic(&symbolic);
      }

      void
      factorise(const Epetra_CrsMatrix &A)
      {
        gather(A);
        umfpack_di_free_numeric(&numeric);
        if (umfpack_di_numeric(starts.data(),
                               rows.data(),
                               column_values.data(),
                               symbolic,
                               &numeric,
                               control,
                               nullptr) != UMFPACK_OK)
          throw SolverFailure("the numeric factorisation (UMFPACK) failed: "
                              "the matrix may be singular");
      }

      void
      solve(double *x, const double *b) const
      {
        if (umfpack_di_solve(UMFPACK_A,
                             starts.data(),
                             rows.data(),
                             column_values.data(),
                             x,
                             b,
                             numeric,
                             control,
                             nullptr) != UMFPACK_OK)
          throw SolverFailure("the direct solve (UMFPACK) failed");
      }

    private:
      /// The matrix's current values in the column arrays.
      void
      gather(const Epetra_CrsMatrix &A)
      {
        int    *row_starts, *columns;
        double *values;
        A.ExtractCrsDataPointers(row_starts, columns, values);
        for (std::size_t q = 0; q < source.size(); ++q)
          column_values[q] = values[source[q]];
      }

      std::vector<int>    starts, rows, source;
      std::vector<double> column_values;
      double              control[UMFPACK_CONTROL];
      void               *symbolic = nullptr;
      void               *numeric  = nullptr;
    };

    DirectFactorisation::DirectFactorisation(const std::string &package)
      : package(package)
    {
    }

    DirectFactorisation::~DirectFactorisation() = default;

    void
    DirectFactorisation::factorise(
      const dealii::TrilinosWrappers::SparseMatrix &A)
    {
      const Epetra_CrsMatrix &matrix = A.trilinos_matrix();
      factorised                     = false;
      if (analysed != &matrix)
        {
          // The factorisation of the old matrix refers to it; until the
          // analysis below succeeds there is none.
          solver.reset();
          umfpack.reset();
          analysed = nullptr;
          if (package == "UMFPACK")
            umfpack = std::make_unique<Umfpack>(matrix);
          else
            {
              problem = std::make_unique<Epetra_LinearProblem>();
              problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&matrix));
              Amesos factory;
              solver.reset(factory.Create(package.c_str(), *problem));
              AssertThrow(solver != nullptr,
                          dealii::ExcMessage("Flow/Direct solver: the Amesos "
                                             "package " +
                                             package + " is not available"));
              if (solver->SymbolicFactorization() != 0)
                throw SolverFailure("the symbolic factorisation (" + package +
                                    ") failed");
            }
          analysed = &matrix;
          ++n_analyses;
        }
      if (umfpack)
        umfpack->factorise(matrix);
      else if (solver->NumericFactorization() != 0)
        throw SolverFailure("the numeric factorisation (" + package +
                            ") failed: the matrix may be singular");
      factorised = true;
      ++n_factorisations;
    }

    void
    DirectFactorisation::solve(
      dealii::TrilinosWrappers::MPI::Vector       &x,
      const dealii::TrilinosWrappers::MPI::Vector &b) const
    {
      AssertThrow(factorised,
                  dealii::ExcMessage("solve without a factorisation"));
      if (umfpack)
        {
          umfpack->solve(x.trilinos_vector()[0], b.trilinos_vector()[0]);
          return;
        }
      problem->SetLHS(&x.trilinos_vector());
      problem->SetRHS(const_cast<Epetra_MultiVector *>(
        static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
      if (solver->Solve() != 0)
        throw SolverFailure("the direct solve (" + package + ") failed");
    }
  } // namespace flow
} // namespace mbshell
