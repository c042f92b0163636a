#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>

#include <mbshell/flow/block_preconditioner.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <memory>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using TrilinosWrappers::MPI::Vector;

    BlockSchurPreconditioner::BlockSchurPreconditioner(
      const TrilinosWrappers::SparseMatrix &J,
      const TrilinosWrappers::SparseMatrix &A,
      const TrilinosWrappers::SparseMatrix &M_p,
      const TrilinosWrappers::SparseMatrix &K_p,
      const double                          nu,
      const double                          a0,
      const std::vector<std::vector<bool>> &velocity_modes)
      : J(J)
      , nu(nu)
      , a0(a0)
      , owned_u(A.locally_owned_range_indices())
      , owned_p(M_p.locally_owned_range_indices())
    {
      // Smoothed aggregation with a Chebyshev smoother of degree 4 before
      // and after the coarse correction: with ML's non-symmetric defaults
      // (smoothing after it only) GMRES to 1e-8 took 184 iterations per
      // Newton iteration at 47k unknowns, with these 62 (doc/flow.md).
      TrilinosWrappers::PreconditionAMG::AdditionalData velocity;
      velocity.elliptic              = true;
      velocity.higher_order_elements = true;
      velocity.smoother_sweeps       = 4;
      velocity.aggregation_threshold = 0.02;
      velocity.constant_modes        = velocity_modes;
      Teuchos::ParameterList              ml;
      std::unique_ptr<Epetra_MultiVector> null_space; // ML copies it
      velocity.set_parameters(ml, null_space, A);
      ml.set("smoother: pre or post", "both");
      amg_A.initialize(A, ml);
      TrilinosWrappers::PreconditionAMG::AdditionalData pressure;
      pressure.elliptic = true;
      amg_K.initialize(K_p, pressure);
      // Lumped mass: row sums of M_p.
      inverse_mass_diagonal.reinit(owned_p, J.get_mpi_communicator());
      Vector ones(owned_p, J.get_mpi_communicator());
      ones = 1.;
      M_p.vmult(inverse_mass_diagonal, ones);
      for (const auto i : owned_p)
        inverse_mass_diagonal[i] = 1. / inverse_mass_diagonal[i];
      inverse_mass_diagonal.compress(VectorOperation::insert);
      const MPI_Comm comm = J.get_mpi_communicator();
      for (Vector *v : {&r_u, &y_u})
        v->reinit(owned_u, comm);
      for (Vector *v : {&r_p, &y_p, &k})
        v->reinit(owned_p, comm);
      for (Vector *v : {&z, &Jz})
        v->reinit(J.locally_owned_range_indices(), comm);
    }

    void
    BlockSchurPreconditioner::vmult(Vector &dst, const Vector &src) const
    {
      // A vector of the Jacobian's layout holds its owned entries in index
      // order: the velocity ones, then the pressure ones (then, on the last
      // rank, the coupling unknowns), so the blocks are slices of it.
      const std::size_t n_owned_u = r_u.locally_owned_size(),
                        n_owned_p = r_p.locally_owned_size();
      std::copy(src.begin(), src.begin() + n_owned_u, r_u.begin());
      std::copy(src.begin() + n_owned_u,
                src.begin() + n_owned_u + n_owned_p,
                r_p.begin());
      // Pressure: y_p = -(nu M^-1 + a0 K^-1) r_p.
      amg_K.vmult(k, r_p);
      for (std::size_t i = 0; i < n_owned_p; ++i)
        y_p.begin()[i] =
          -(nu * inverse_mass_diagonal.begin()[i] * r_p.begin()[i] +
            a0 * k.begin()[i]);
      // Velocity: y_u = A^-1 (r_u - B^T y_p), B^T y_p from J [0; y_p].
      z = 0.;
      std::copy(y_p.begin(), y_p.end(), z.begin() + n_owned_u);
      J.vmult(Jz, z);
      for (std::size_t i = 0; i < n_owned_u; ++i)
        r_u.begin()[i] -= Jz.begin()[i];
      amg_A.vmult(y_u, r_u);
      std::copy(y_u.begin(), y_u.end(), dst.begin());
      std::copy(y_p.begin(), y_p.end(), dst.begin() + n_owned_u);
    }

    CoupledBlockPreconditioner::CoupledBlockPreconditioner(
      const TrilinosWrappers::SparseMatrix     &J,
      std::unique_ptr<BlockSchurPreconditioner> fluid_preconditioner,
      const unsigned int                        n_extra)
      : J(J)
      , fluid(std::move(fluid_preconditioner))
      , n_extra(n_extra)
    {
      if (n_extra == 0)
        return;
      const MPI_Comm                comm    = J.get_mpi_communicator();
      const IndexSet               &owned   = J.locally_owned_range_indices();
      const types::global_dof_index n_fluid = owned.size() - n_extra;
      owns_extra                            = owned.is_element(n_fluid);
      n_owned_fluid = owned.n_elements() - (owns_extra ? n_extra : 0);
      w.reinit(owned, comm);
      Jw.reinit(owned, comm);
      Vector              e(owned, comm), column(owned, comm);
      std::vector<double> s_tilde(n_extra * n_extra, 0.);
      Z.resize(n_extra);
      for (unsigned int j = 0; j < n_extra; ++j)
        {
          // Column j of J: C's column j above, S's below.
          e = 0.;
          if (owns_extra)
            e[n_fluid + j] = 1.;
          e.compress(VectorOperation::insert);
          J.vmult(column, e);
          if (owns_extra)
            for (unsigned int i = 0; i < n_extra; ++i)
              {
                s_tilde[i * n_extra + j] = column.begin()[n_owned_fluid + i];
                column.begin()[n_owned_fluid + i] = 0.;
              }
          Z[j].reinit(owned, comm);
          fluid->vmult(Z[j], column);
          // S~ = S - D Z: D Z_j is J Z_j in the coupling rows (Z_j has no
          // coupling entries).
          J.vmult(Jw, Z[j]);
          if (owns_extra)
            for (unsigned int i = 0; i < n_extra; ++i)
              s_tilde[i * n_extra + j] -= Jw.begin()[n_owned_fluid + i];
        }
      Utilities::MPI::sum(s_tilde, comm, s_tilde);
      schur = std::make_unique<LAPACKFullMatrix<double>>(n_extra, n_extra);
      for (unsigned int i = 0; i < n_extra; ++i)
        for (unsigned int j = 0; j < n_extra; ++j)
          (*schur)(i, j) = s_tilde[i * n_extra + j];
      schur->compute_lu_factorization();
    }

    CoupledBlockPreconditioner::~CoupledBlockPreconditioner() = default;

    void
    CoupledBlockPreconditioner::vmult(Vector &dst, const Vector &src) const
    {
      if (n_extra == 0)
        return fluid->vmult(dst, src);
      const MPI_Comm comm = J.get_mpi_communicator();
      fluid->vmult(w, src); // w's coupling entries stay 0
      J.vmult(Jw, w);
      dealii::Vector<double> y(n_extra);
      if (owns_extra)
        for (unsigned int i = 0; i < n_extra; ++i)
          y[i] = src.begin()[n_owned_fluid + i] - Jw.begin()[n_owned_fluid + i];
      Utilities::MPI::sum(y, comm, y);
      schur->solve(y);
      std::copy(w.begin(), w.begin() + n_owned_fluid, dst.begin());
      for (unsigned int j = 0; j < n_extra; ++j)
        {
          const double *z = Z[j].begin();
          double       *d = dst.begin();
          for (std::size_t k = 0; k < n_owned_fluid; ++k)
            d[k] -= y[j] * z[k];
        }
      if (owns_extra)
        for (unsigned int i = 0; i < n_extra; ++i)
          dst.begin()[n_owned_fluid + i] = y[i];
    }
  } // namespace flow
} // namespace mbshell
