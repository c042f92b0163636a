#ifndef mbshell_flow_winslow_h
#define mbshell_flow_winslow_h

#include <deal.II/base/tensor.h>

#include <limits>

namespace mbshell
{
  namespace flow
  {
    /**
     * The Winslow (inverse-harmonic) mesh functional of a deformation
     * gradient F = dx/dX in the meridian plane: W(F) = |F|^2 / det F.
     * W >= 2 with equality exactly for conformal F (a rotation times a
     * scaling), so W - 2 measures how much a cell's shape is distorted
     * relative to its reference; W -> infinity as det F -> 0+, a barrier
     * against folding. Minimising the integral of W over the reference
     * domain is the same as minimising the Dirichlet energy of the inverse
     * map X(x) over the deformed domain: the reference coordinates become
     * harmonic functions of the deformed ones (Winslow 1966; the reference
     * study's elliptic grid with eps1 = 0).
     */
    namespace winslow
    {
      /// dJ/dF of J = det F.
      inline dealii::Tensor<2, 2>
      cofactor(const dealii::Tensor<2, 2> &F)
      {
        dealii::Tensor<2, 2> C;
        C[0][0] = F[1][1];
        C[0][1] = -F[1][0];
        C[1][0] = -F[0][1];
        C[1][1] = F[0][0];
        return C;
      }

      /// W(F); +infinity when det F <= 0 (a folded point).
      inline double
      energy_density(const dealii::Tensor<2, 2> &F)
      {
        const double J = dealii::determinant(F);
        return J > 0. ? dealii::scalar_product(F, F) / J :
                        std::numeric_limits<double>::infinity();
      }

      /// dW/dF = 2 F / J - |F|^2 cof(F) / J^2.
      inline dealii::Tensor<2, 2>
      stress(const dealii::Tensor<2, 2> &F)
      {
        const double J = dealii::determinant(F);
        const double a = dealii::scalar_product(F, F);
        return (2. / J) * F - (a / (J * J)) * cofactor(F);
      }

      /// The second derivative applied to G: d/ds stress(F + s G) at s = 0
      /// (cof is linear in 2D, d cof(F)[G] = cof(G)).
      inline dealii::Tensor<2, 2>
      stress_derivative(const dealii::Tensor<2, 2> &F,
                        const dealii::Tensor<2, 2> &G)
      {
        const double               J  = dealii::determinant(F);
        const double               a  = dealii::scalar_product(F, F);
        const dealii::Tensor<2, 2> C  = cofactor(F);
        const double               CG = dealii::scalar_product(C, G);
        const double               FG = dealii::scalar_product(F, G);
        return (2. / J) * G - (2. * CG / (J * J)) * F -
               (2. * FG / (J * J)) * C - (a / (J * J)) * cofactor(G) +
               (2. * a * CG / (J * J * J)) * C;
      }
    } // namespace winslow
  }   // namespace flow
} // namespace mbshell

#endif
