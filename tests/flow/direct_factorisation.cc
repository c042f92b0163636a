// flow::DirectFactorisation keeps the symbolic analysis of a matrix and
// recomputes only the numeric factors when the same matrix object changes
// its values: for KLU, MUMPS and UMFPACK, an unsymmetric tridiagonal matrix is
// factorised, its values are changed (another diagonal and coupling),
// refactorised, and each solve must leave a residual |A x - b| / |b| below
// 1e-12 with the matrix it was factorised from; one analysis for two
// factorisations; a new matrix object is analysed again.

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/direct_factorisation.h>

#include <fstream>

#include "../tests.h"

using namespace dealii;

namespace
{
  const unsigned int n = 60;

  /// diagonal d + i/n, off-diagonals -c (an unsymmetric variant: -c/2 above).
  void
  fill(TrilinosWrappers::SparseMatrix &A, const double d, const double c)
  {
    A = 0.;
    for (unsigned int i = 0; i < n; ++i)
      {
        A.set(i, i, d + double(i) / n);
        if (i > 0)
          A.set(i, i - 1, -c);
        if (i + 1 < n)
          A.set(i, i + 1, -0.5 * c);
      }
    A.compress(VectorOperation::insert);
  }

  double
  relative_residual(const TrilinosWrappers::SparseMatrix &A,
                    const TrilinosWrappers::MPI::Vector  &x,
                    const TrilinosWrappers::MPI::Vector  &b)
  {
    TrilinosWrappers::MPI::Vector r(b);
    A.vmult(r, x);
    r -= b;
    return r.l2_norm() / b.l2_norm();
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    out = golden_output(0., 0.);
  IndexSet                         all(n);
  all.add_range(0, n);
  DynamicSparsityPattern dsp(n, n);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = (i > 0 ? i - 1 : 0); j < std::min(n, i + 2); ++j)
      dsp.add(i, j);
  for (const std::string package : {"Amesos_Klu", "Amesos_Mumps", "UMFPACK"})
    {
      // The matrices outlive the factorisation (Amesos refers to them).
      TrilinosWrappers::SparseMatrix A, B;
      A.reinit(all, all, dsp, MPI_COMM_WORLD);
      TrilinosWrappers::MPI::Vector b(all, MPI_COMM_WORLD), x(b);
      for (unsigned int i = 0; i < n; ++i)
        b[i] = 1. + std::sin(double(i));
      mbshell::flow::DirectFactorisation factors(package);
      fill(A, 2., 1.);
      factors.factorise(A);
      factors.solve(x, b);
      const double first = relative_residual(A, x, b);
      fill(A, 5., -2.);
      factors.factorise(A);
      factors.solve(x, b);
      const double second = relative_residual(A, x, b);
      B.reinit(all, all, dsp, MPI_COMM_WORLD);
      fill(B, 3., 0.5);
      factors.factorise(B);
      factors.solve(x, b);
      const double third = relative_residual(B, x, b);
      std::cout << package << ": residuals " << first << ", " << second << ", "
                << third << "; " << factors.analyses() << " analyses, "
                << factors.factorisations() << " factorisations" << std::endl;
      const bool solves = first < 1e-12 && second < 1e-12 && third < 1e-12;
      out << package << ": every solve with its own matrix (1e-12): " << solves
          << ", analyses " << factors.analyses() << ", factorisations "
          << factors.factorisations() << std::endl;
      MBSHELL_CHECK(solves && factors.analyses() == 2 &&
                      factors.factorisations() == 3,
                    package);
    }
}
