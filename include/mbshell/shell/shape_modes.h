#ifndef mbshell_shell_shape_modes_h
#define mbshell_shell_shape_modes_h

#include <deal.II/lac/vector.h>

#include <mbshell/shell/shell_model.h>

#include <vector>

namespace mbshell
{
  namespace shell
  {
    /**
     * Legendre coefficients about the volume centroid, computed along the
     * Lagrangian curve (model.md §8), so that re-entrant shapes are handled:
     * c_n = (2n+1)/2 int f P_n(cos theta) sin theta theta_xi dxi,
     * theta the polar angle about the centroid. With f = r these are the
     * shape modes a_n.
     */
    std::vector<double>
    shape_modes(const ShellModel             &model,
                const dealii::Vector<double> &q,
                const unsigned int            n_max);

    /**
     * Legendre coefficients of the normal component of a displacement dq
     * (e.g. an eigenvector) on the shape q.
     */
    std::vector<double>
    normal_displacement_modes(const ShellModel             &model,
                              const dealii::Vector<double> &q,
                              const dealii::Vector<double> &dq,
                              const unsigned int            n_max);

    /// Index n >= 0 of the largest |c_n|, n = 0..n_max.
    unsigned int
    dominant_mode(const std::vector<double> &coefficients);
  } // namespace shell
} // namespace mbshell

#endif
