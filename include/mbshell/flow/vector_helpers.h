#ifndef mbshell_flow_vector_helpers_h
#define mbshell_flow_vector_helpers_h

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Epetra_BlockMap.h>
#include <Epetra_FEVector.h>

namespace mbshell
{
  namespace flow
  {
    /// Whether two maps hold the same elements in the same local order on
    /// every rank (collective on all ranks, unlike Epetra's SameAs, which
    /// returns early on a rank whose maps share their data).
    inline bool
    same_layout(const Epetra_BlockMap &a,
                const Epetra_BlockMap &b,
                const MPI_Comm         comm)
    {
      bool same = a.PointSameAs(b);
      if (!same && a.NumMyElements() == b.NumMyElements())
        {
          same = true;
          for (int i = 0; same && i < a.NumMyElements(); ++i)
            same = a.GID64(i) == b.GID64(i);
        }
      return dealii::Utilities::MPI::min(same ? 1 : 0, comm) == 1;
    }

    /// out += factor * in over the locally owned entries of out, for an in
    /// with or without ghost entries (Trilinos' own operations need equal
    /// layouts, and assigning a ghosted vector re-initialises the target).
    /// Equal layouts (one rank, or two owned vectors) take Trilinos' update
    /// instead of a map lookup per entry.
    inline void
    add_owned(const double                                 factor,
              const dealii::TrilinosWrappers::MPI::Vector &in,
              dealii::TrilinosWrappers::MPI::Vector       &out)
    {
      if (same_layout(in.trilinos_vector().Map(),
                      out.trilinos_vector().Map(),
                      out.get_mpi_communicator()))
        {
          out.trilinos_vector().Update(factor, in.trilinos_vector(), 1.);
          return;
        }
      for (const auto i : out.locally_owned_elements())
        out[i] += factor * in[i];
      out.compress(dealii::VectorOperation::insert);
    }
  } // namespace flow
} // namespace mbshell

#endif
