#include <mbshell/flow/block_preconditioner.h>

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
      const unsigned int                    n_velocity,
      const double                          nu,
      const double                          a0,
      const std::vector<std::vector<bool>> &velocity_modes)
      : J(J)
      , n_u(n_velocity)
      , nu(nu)
      , a0(a0)
      , owned_u(A.locally_owned_range_indices())
      , owned_p(M_p.locally_owned_range_indices())
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData velocity;
      velocity.elliptic              = false;
      velocity.higher_order_elements = true;
      velocity.smoother_sweeps       = 2;
      velocity.aggregation_threshold = 0.02;
      velocity.constant_modes        = velocity_modes;
      amg_A.initialize(A, velocity);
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
    }

    void
    BlockSchurPreconditioner::vmult(Vector &dst, const Vector &src) const
    {
      const MPI_Comm comm = J.get_mpi_communicator();
      Vector         r_u(owned_u, comm), r_p(owned_p, comm), y_u(owned_u, comm),
        y_p(owned_p, comm), k(owned_p, comm);
      for (const auto i : owned_u)
        r_u[i] = src[i];
      for (const auto i : owned_p)
        r_p[i] = src[i + n_u];
      r_u.compress(VectorOperation::insert);
      r_p.compress(VectorOperation::insert);
      // Pressure: y_p = -(nu M^-1 + a0 K^-1) r_p.
      amg_K.vmult(k, r_p);
      for (const auto i : owned_p)
        y_p[i] = -(nu * inverse_mass_diagonal[i] * r_p[i] + a0 * k[i]);
      y_p.compress(VectorOperation::insert);
      // Velocity: y_u = A^-1 (r_u - B^T y_p), B^T y_p from J [0; y_p].
      Vector z(dst), Jz(dst);
      z = 0.;
      for (const auto i : owned_p)
        z[i + n_u] = y_p[i];
      z.compress(VectorOperation::insert);
      J.vmult(Jz, z);
      for (const auto i : owned_u)
        r_u[i] -= Jz[i];
      r_u.compress(VectorOperation::insert);
      amg_A.vmult(y_u, r_u);
      for (const auto i : owned_u)
        dst[i] = y_u[i];
      for (const auto i : owned_p)
        dst[i + n_u] = y_p[i];
      dst.compress(VectorOperation::insert);
    }
  } // namespace flow
} // namespace mbshell
