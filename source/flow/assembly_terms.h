#ifndef mbshell_flow_assembly_terms_h
#define mbshell_flow_assembly_terms_h

// The terms of the flow's local assembly (flow_assembly.cc puts them
// together, one class per term in the manner of Lethe's assemblers): the
// ALE Navier-Stokes cell term with the hoop terms, and the far-field
// pressure's face load. The coupling's own rows are
// AxisymmetricNavierStokes::add_extra_terms.

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace mbshell
{
  namespace flow
  {
    /// The step's fields at the quadrature points of one cell: velocity,
    /// its gradient, pressure, the BDF time derivative of the velocity
    /// along the mesh and the mesh velocity.
    struct CellFields
    {
      explicit CellFields(const unsigned int n_q)
        : u(n_q)
        , w(n_q)
        , u_t(n_q)
        , grad_u(n_q)
        , p(n_q)
      {
      }
      std::vector<dealii::Tensor<1, 2>> u, w, u_t;
      std::vector<dealii::Tensor<2, 2>> grad_u;
      std::vector<double>               p;
    };

    /**
     * The ALE Navier-Stokes equations in the meridian half-plane, weighted
     * by x (doc/theory/model.md §5): momentum with the hoop viscous term
     * 2/Re u_x/x^2 and the hoop pressure term, continuity with u_x/x. The
     * residual (b = -R) and, if asked, its Jacobian (the convection by
     * u - w, the BDF weight a0) of one cell.
     */
    class NavierStokesCellTerm
    {
    public:
      NavierStokesCellTerm(const dealii::FESystem<2> &fe, const double Re);

      void
      assemble(const dealii::FEValues<2>  &fev,
               const CellFields           &fields,
               const double                a0,
               dealii::FullMatrix<double> *A,
               dealii::Vector<double>     &b) const;

    private:
      const unsigned int n;
      const double       nu2;
      /// Every shape function of the Taylor-Hood element has one nonzero
      /// component (0, 1 velocity, 2 pressure).
      std::vector<unsigned int>                 component;
      mutable std::vector<double>               value, transport;
      mutable std::vector<dealii::Tensor<1, 2>> gradient;
    };

    /**
     * The far-field pressure on the outer sphere: the traction -P_far n
     * tested by the velocity, load_i = int x phi_i.n ds of one face (the
     * caller multiplies by -P_far and adds the coupled volume term's
     * Jacobian).
     */
    class FarFieldPressureTerm
    {
    public:
      FarFieldPressureTerm(const dealii::Mapping<2>  &mapping,
                           const dealii::FESystem<2> &fe);

      /// The load of face f of cell.
      const dealii::Vector<double> &
      load(const dealii::DoFHandler<2>::active_cell_iterator &cell,
           const unsigned int                                 f);

    private:
      dealii::FEFaceValues<2> face_fev;
      dealii::Vector<double>  face_load;
    };
  } // namespace flow
} // namespace mbshell

#endif
