// The terms of the flow's local assembly (assembly_terms.h).

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>

#include "assembly_terms.h"

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    NavierStokesCellTerm::NavierStokesCellTerm(const FESystem<2> &fe,
                                               const double       Re)
      : n(fe.dofs_per_cell)
      , nu2(2. / Re)
      , component(n)
      , value(n)
      , transport(n)
      , gradient(n)
    {
      for (unsigned int i = 0; i < n; ++i)
        component[i] = fe.system_to_component_index(i).first;
    }

    void
    NavierStokesCellTerm::assemble(const FEValues<2>      &fev,
                                   const CellFields       &f,
                                   const double            a0,
                                   FullMatrix<double>     *A,
                                   dealii::Vector<double> &b) const
    {
      const bool with_jacobian = A != nullptr;
      // Locals, not members: a store into b or A may alias a double member
      // (nu2) for the compiler, which would reload it in the inner loop.
      const unsigned int        n         = this->n;
      const double              nu2       = this->nu2;
      const unsigned int *const component = this->component.data();
      double *const             value     = this->value.data();
      double *const             transport = this->transport.data();
      Tensor<1, 2> *const       gradient  = this->gradient.data();
      // The products below are written per component instead of with
      // vector- and tensor-valued shape functions.
      for (const unsigned int q : fev.quadrature_point_indices())
        {
          const double                x     = fev.quadrature_point(q)[0];
          const double                dx    = fev.JxW(q);
          const Tensor<1, 2>          conv  = f.u[q] - f.w[q];
          const SymmetricTensor<2, 2> D_u   = symmetrize(f.grad_u[q]);
          const double                div_u = trace(f.grad_u[q]);
          const Tensor<1, 2>          accel = f.u_t[q] + f.grad_u[q] * conv;
          const Tensor<2, 2>         &G     = f.grad_u[q];
          const double                p     = f.p[q];
          for (unsigned int i = 0; i < n; ++i)
            {
              value[i]    = fev.shape_value(i, q);
              gradient[i] = fev.shape_grad(i, q);
              // a0 phi_j + conv . grad phi_j, the time derivative and
              // the convection of a velocity shape function
              transport[i] = a0 * value[i] + gradient[i] * conv;
            }
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int  ci = component[i];
              const double        vi = value[i];
              const Tensor<1, 2> &gi = gradient[i];
              double              R;
              if (ci == 2)
                R = -vi * (x * div_u + f.u[q][0]);
              else
                {
                  R = x * (vi * accel[ci] +
                           nu2 * (D_u[ci][0] * gi[0] + D_u[ci][1] * gi[1]) -
                           p * gi[ci]);
                  if (ci == 0)
                    R += nu2 * f.u[q][0] * vi / x - p * vi;
                }
              b(i) -= R * dx;
              if (!with_jacobian)
                continue;
              for (unsigned int j = 0; j < n; ++j)
                {
                  const unsigned int  cj = component[j];
                  const double        vj = value[j];
                  const Tensor<1, 2> &gj = gradient[j];
                  double              J  = 0.;
                  if (ci == 2)
                    {
                      if (cj != 2)
                        J = -vi * (x * gj[cj] + (cj == 0 ? vj : 0.));
                    }
                  else if (cj == 2)
                    J = -vj * (x * gi[ci] + (ci == 0 ? vi : 0.));
                  else
                    {
                      // phi_i.(a0 phi_j + grad phi_j conv + grad u
                      // phi_j) + nu2 D(phi_j) : D(phi_i)
                      J =
                        x * (vi * G[ci][cj] * vj + 0.5 * nu2 * gj[ci] * gi[cj]);
                      if (ci == cj)
                        J += x * (vi * transport[j] + 0.5 * nu2 * (gj * gi));
                      if (ci == 0 && cj == 0)
                        J += nu2 * vj * vi / x;
                    }
                  (*A)(i, j) += J * dx;
                }
            }
        }
    }

    FarFieldPressureTerm::FarFieldPressureTerm(const Mapping<2>  &mapping,
                                               const FESystem<2> &fe)
      : face_fev(mapping,
                 fe,
                 QGauss<1>(3),
                 update_values | update_normal_vectors |
                   update_quadrature_points | update_JxW_values)
      , face_load(fe.dofs_per_cell)
    {
    }

    const dealii::Vector<double> &
    FarFieldPressureTerm::load(const DoFHandler<2>::active_cell_iterator &cell,
                               const unsigned int                         f)
    {
      const FEValuesExtractors::Vector velocity(0);
      face_fev.reinit(cell, f);
      face_load = 0.;
      for (const unsigned int q : face_fev.quadrature_point_indices())
        {
          const double x = face_fev.quadrature_point(q)[0];
          for (unsigned int i = 0; i < face_load.size(); ++i)
            face_load(i) +=
              x * (face_fev[velocity].value(i, q) * face_fev.normal_vector(q)) *
              face_fev.JxW(q);
        }
      return face_load;
    }
  } // namespace flow
} // namespace mbshell
