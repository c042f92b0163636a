#ifndef mbshell_flow_reference_cells_h
#define mbshell_flow_reference_cells_h

// The reference cells of the ALE mesh (mesh_motion.cc builds them; the
// Laplace extension and the Winslow minimiser assemble from them).

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace mbshell
{
  namespace flow
  {
    /// The reference cells' geometry, computed once: the reference never
    /// changes, so both motions assemble from these without a mapping.
    struct ReferenceCells
    {
      struct Cell
      {
        std::vector<dealii::types::global_dof_index> indices;
        /// The same dofs' local indices in the ghosted displacement.
        std::vector<int> local_indices;
        double                                       weight; // |K|^-stiffening
        std::vector<double>                          JxW;
        std::vector<dealii::Tensor<2, 2>> gradients; // [q * n_dofs + i]
        /// The scalar shape gradients of the base element [q * n_base + k]
        /// (the nonzero row of every vector one, a quarter of the memory
        /// that F = I + grad d streams): at the quadrature points, and at
        /// the 3x3 Gauss-Lobatto points (vertices included), where the
        /// quality monitor looks: no trial mesh may fold there either.
        std::vector<dealii::Tensor<1, 2>> rows, check_rows;
      };
      unsigned int      n_dofs = 0, n_q = 0;
      /// The vector component of each dof (the only nonzero row of its
      /// shape gradient) and its base element function.
      std::vector<unsigned int> component, base;
      unsigned int              n_base = 0;
      std::vector<Cell>         list;

      const dealii::Tensor<2, 2> &
      gradient(const Cell &c, const unsigned int q, const unsigned int i) const
      {
        return c.gradients[q * n_dofs + i];
      }

      /// F = I + grad d at every point of a cell, from the scalar shape
      /// gradients there (Cell::rows or Cell::check_rows).
      void
      deformation_gradients(const std::vector<dealii::Tensor<1, 2>> &rows,
                            const dealii::Vector<double>            &d_local,
                            std::vector<dealii::Tensor<2, 2>>       &F) const
      {
        F.assign(rows.size() / n_base, dealii::unit_symmetric_tensor<2>());
        for (unsigned int q = 0; q < F.size(); ++q)
          for (unsigned int i = 0; i < n_dofs; ++i)
            F[q][component[i]] += d_local[i] * rows[q * n_base + base[i]];
      }

      /// P : grad phi_i, from the scalar row of phi_i at quadrature point q.
      double
      contract(const Cell                 &c,
               const dealii::Tensor<2, 2> &P,
               const unsigned int          q,
               const unsigned int          i) const
      {
        return P[component[i]] * c.rows[q * n_base + base[i]];
      }

      /// The Laplace cell matrix weight * int grad phi_i : grad phi_j.
      void
      laplace_matrix(const Cell &c, dealii::FullMatrix<double> &A) const
      {
        A = 0.;
        for (unsigned int q = 0; q < n_q; ++q)
          for (unsigned int i = 0; i < n_dofs; ++i)
            for (unsigned int j = 0; j < n_dofs; ++j)
              A(i, j) +=
                c.weight *
                dealii::scalar_product(gradient(c, q, i), gradient(c, q, j)) *
                c.JxW[q];
      }
    };
  } // namespace flow
} // namespace mbshell

#endif
