#ifndef mbshell_flow_cell_local_indices_h
#define mbshell_flow_cell_local_indices_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/vector_helpers.h>

#include <memory>
#include <vector>

namespace mbshell
{
  namespace flow
  {
    /**
     * The local indices, in one Trilinos vector layout, of the dofs of
     * every locally owned cell, so that a cell's values of any vector of
     * that layout are read from its local array. Read by global index,
     * every entry costs a map lookup. A vector of another layout is read by
     * global index.
     */
    class CellLocalIndices
    {
    public:
      using Vector = dealii::TrilinosWrappers::MPI::Vector;

      /// Whether v has the layout of the indices and every entry of the
      /// owned cells is in it (a comparison of the maps, collective); the
      /// indices are rebuilt for v's layout first if rebuild is set and
      /// they do not match.
      bool
      prepare(const dealii::DoFHandler<2> &dofs,
              const Vector                &v,
              const bool                   rebuild)
      {
        const Epetra_BlockMap &v_map = v.trilinos_vector().Map();
        const MPI_Comm         comm  = v.get_mpi_communicator();
        if (map && same_layout(v_map, *map, comm))
          return complete;
        if (!rebuild)
          return false;
        map = std::make_unique<Epetra_BlockMap>(v_map);
        n   = dofs.get_fe().dofs_per_cell;
        local.assign(dofs.get_triangulation().n_active_cells() * n, -1);
        complete = true;
        std::vector<dealii::types::global_dof_index> indices(n);
        for (const auto &cell : dofs.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(indices);
              for (unsigned int i = 0; i < n; ++i)
                {
                  const int lid = map->LID(
                    static_cast<dealii::TrilinosWrappers::types::int_type>(
                      indices[i]));
                  local[cell->active_cell_index() * n + i] = lid;
                  complete = complete && lid >= 0;
                }
            }
        complete = dealii::Utilities::MPI::min(complete ? 1 : 0, comm) == 1;
        return complete;
      }

      /// The local indices of the dofs of a locally owned cell, in the
      /// order of its get_dof_indices().
      const int *
      of(const unsigned int active_cell_index) const
      {
        return &local[active_cell_index * n];
      }

      /// The values of v at the dofs of a locally owned cell (indices: its
      /// get_dof_indices()) into out: from v's local array through local
      /// if it is not null (prepare() returned true for v), by global index
      /// otherwise.
      static void
      read(const CellLocalIndices *local,
           const Vector           &v,
           const unsigned int      active_cell_index,
           const std::vector<dealii::types::global_dof_index> &indices,
           double                                             *out)
      {
        if (local)
          {
            const int    *lid    = local->of(active_cell_index);
            const double *values = v.trilinos_vector()[0];
            for (std::size_t i = 0; i < indices.size(); ++i)
              out[i] = values[lid[i]];
          }
        else
          for (std::size_t i = 0; i < indices.size(); ++i)
            out[i] = v[indices[i]];
      }

    private:
      std::unique_ptr<Epetra_BlockMap> map;
      unsigned int                     n        = 0;
      bool                             complete = false;
      std::vector<int>                 local;
    };
  } // namespace flow
} // namespace mbshell

#endif
