#ifndef mbshell_flow_vector_helpers_h
#define mbshell_flow_vector_helpers_h

#include <deal.II/lac/trilinos_vector.h>

namespace mbshell
{
  namespace flow
  {
    /// out += factor * in over the locally owned entries of out, for an in
    /// with or without ghost entries (Trilinos' own operations need equal
    /// layouts, and assigning a ghosted vector re-initialises the target).
    inline void
    add_owned(const double                                 factor,
              const dealii::TrilinosWrappers::MPI::Vector &in,
              dealii::TrilinosWrappers::MPI::Vector       &out)
    {
      for (const auto i : out.locally_owned_elements())
        out[i] += factor * in[i];
      out.compress(dealii::VectorOperation::insert);
    }
  } // namespace flow
} // namespace mbshell

#endif
