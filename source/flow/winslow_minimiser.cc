#include <mbshell/flow/direct_factorisation.h>
#include <mbshell/flow/vector_helpers.h>
#include <mbshell/flow/winslow.h>

#include "reference_cells.h"
#include "winslow_minimiser.h"

#include <cmath>
#include <limits>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using Vector = TrilinosWrappers::MPI::Vector;

    WinslowMinimiser::WinslowMinimiser(
      const ReferenceCells            &cells,
      const AffineConstraints<double> &homogeneous,
      const IndexSet                  &owned,
      const IndexSet                  &relevant,
      const DynamicSparsityPattern    &dsp,
      MPI_Comm                         comm,
      const std::string               &direct_solver,
      const double                     tolerance)
      : cells(cells)
      , homogeneous(homogeneous)
      , owned(owned)
      , relevant(relevant)
      , comm(comm)
      , tolerance(tolerance)
      , hessian_factors(std::make_unique<DirectFactorisation>(direct_solver))
    {
      hessian.reinit(owned, owned, dsp, comm);
    }

    WinslowMinimiser::~WinslowMinimiser() = default;

    bool
    WinslowMinimiser::minimise(Vector &d_owned)
    {
      const unsigned int max_iterations = 30;
      Vector             d(owned, relevant, comm), trial(owned, relevant, comm);
      d        = d_owned;
      double E = energy(d);
      if (!std::isfinite(E))
        return false;
      Vector residual(owned, comm), update(owned, comm),
        trial_owned(owned, comm);
      double previous_norm = std::numeric_limits<double>::infinity();
      bool   fresh         = false;
      for (unsigned int it = 0; it < max_iterations; ++it)
        {
          if (!hessian_current)
            {
              assemble(d, residual, true);
              hessian_factors->factorise(hessian);
              hessian_current = true;
              fresh           = true;
              ++total_factorisations;
            }
          else
            assemble(d, residual, false);
          ++total_newton_iterations;
          residual *= -1.;
          hessian_factors->solve(update, residual);
          homogeneous.distribute(update);
          const double norm  = update.linfty_norm();
          const double slope = -(residual * update); // gradient . update
          if (norm <= tolerance)
            {
              add_owned(1., update, d_owned);
              return true;
            }
          // Backtracking (Armijo) on the energy, which is infinite for a
          // folded quadrature point; the round-off allowance lets the full
          // step through once the energy change is below it.
          double alpha    = 1.;
          bool   accepted = false;
          for (unsigned int k = 0; slope < 0. && k < 30; ++k)
            {
              trial_owned = d_owned;
              add_owned(alpha, update, trial_owned);
              trial            = trial_owned;
              const double E_t = energy(trial);
              if (std::isfinite(E_t) &&
                  E_t <= E + 1e-4 * alpha * slope + 1e-13 * std::abs(E))
                {
                  accepted = true;
                  E        = E_t;
                  break;
                }
              alpha *= 0.5;
            }
          if (!accepted)
            {
              if (fresh)
                return false;
              hessian_current = false; // retry with the exact Hessian
              continue;
            }
          d_owned = trial_owned;
          d       = d_owned;
          // A lagged Hessian that contracts slowly is refreshed.
          if (alpha < 1. || alpha * norm > 0.25 * previous_norm)
            hessian_current = false;
          previous_norm = alpha * norm;
          fresh         = false;
        }
      return false;
    }

    void
    WinslowMinimiser::assemble(const Vector &d,
                               Vector       &residual,
                               const bool    with_matrix)
    {
      const unsigned int        n = cells.n_dofs;
      FullMatrix<double>        A(n, n);
      dealii::Vector<double>    r(n), d_local(n);
      std::vector<Tensor<2, 2>> F, DG(n);
      residual.reinit(owned, comm);
      if (with_matrix)
        hessian = 0.;
      for (const auto &cell : cells.list)
        {
          for (unsigned int i = 0; i < n; ++i)
            d_local[i] = d[cell.indices[i]];
          cells.deformation_gradients(cell.rows, d_local, F);
          A = 0.;
          r = 0.;
          for (unsigned int q = 0; q < cells.n_q; ++q)
            {
              const double       w = cell.weight * cell.JxW[q];
              const Tensor<2, 2> P = winslow::stress(F[q]);
              for (unsigned int i = 0; i < n; ++i)
                r[i] += w * cells.contract(cell, P, q, i);
              if (!with_matrix)
                continue;
              // The tangent is linear in the direction: apply it to the
              // shape gradients once each.
              for (unsigned int j = 0; j < n; ++j)
                DG[j] =
                  winslow::stress_derivative(F[q], cells.gradient(cell, q, j));
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  A(i, j) +=
                    w * scalar_product(cells.gradient(cell, q, i), DG[j]);
            }
          if (with_matrix)
            homogeneous.distribute_local_to_global(
              A, r, cell.indices, hessian, residual);
          else
            homogeneous.distribute_local_to_global(r, cell.indices, residual);
        }
      residual.compress(VectorOperation::add);
      if (with_matrix)
        hessian.compress(VectorOperation::add);
    }

    double
    WinslowMinimiser::energy(const Vector &d) const
    {
      const unsigned int        n = cells.n_dofs;
      dealii::Vector<double>    d_local(n);
      std::vector<Tensor<2, 2>> F;
      double                    E = 0.;
      for (const auto &cell : cells.list)
        {
          for (unsigned int i = 0; i < n; ++i)
            d_local[i] = d[cell.indices[i]];
          cells.deformation_gradients(cell.check_rows, d_local, F);
          for (const auto &F_check : F)
            if (!(determinant(F_check) > 0.))
              E = std::numeric_limits<double>::infinity();
          cells.deformation_gradients(cell.rows, d_local, F);
          for (unsigned int q = 0; q < cells.n_q; ++q)
            E += cell.weight * cell.JxW[q] * winslow::energy_density(F[q]);
        }
      return Utilities::MPI::sum(E, comm);
    }

  } // namespace flow
} // namespace mbshell
