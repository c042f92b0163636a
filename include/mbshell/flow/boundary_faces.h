#ifndef mbshell_flow_boundary_faces_h
#define mbshell_flow_boundary_faces_h

#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>

namespace mbshell
{
  namespace flow
  {
    /// f(cell, face_no) for every face with boundary id `id` of the locally
    /// owned cells (the interface and far-field integrals).
    template <typename Function>
    void
    for_each_boundary_face(const dealii::DoFHandler<2>     &dofs,
                           const dealii::types::boundary_id id,
                           const Function                  &f)
    {
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int face : cell->face_indices())
            if (cell->face(face)->at_boundary() &&
                cell->face(face)->boundary_id() == id)
              f(cell, face);
    }
  } // namespace flow
} // namespace mbshell

#endif
