#include <mbshell/core/exceptions.h>
#include <mbshell/flow/direct_factorisation.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>

namespace mbshell
{
  namespace flow
  {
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
      if (analysed != &matrix)
        {
          solver.reset(); // it refers to the old problem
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
          analysed = &matrix;
          ++n_analyses;
        }
      factorised = false;
      if (solver->NumericFactorization() != 0)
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
      problem->SetLHS(&x.trilinos_vector());
      problem->SetRHS(const_cast<Epetra_MultiVector *>(
        static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
      if (solver->Solve() != 0)
        throw SolverFailure("the direct solve (" + package + ") failed");
    }
  } // namespace flow
} // namespace mbshell
