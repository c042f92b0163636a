#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <mbshell/flow/boundary_faces.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/vector_helpers.h>

#include <limits>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      /// Boundary data of the mesh motion: interface function, rigid shift
      /// on the far field, d_x = 0 on the axis.
      void
      make_constraints(const DoFHandler<2>       &dofs,
                       const Mapping<2>          &reference,
                       const IndexSet            &relevant,
                       const Function<2>         &interface_displacement,
                       const double               shift_z,
                       AffineConstraints<double> &c)
      {
        c.clear();
        c.reinit(relevant);
        DoFTools::make_hanging_node_constraints(dofs, c);
        VectorTools::interpolate_boundary_values(
          reference, dofs, boundary::interface, interface_displacement, c);
        const Functions::ConstantFunction<2> shift(
          std::vector<double>{0., shift_z});
        VectorTools::interpolate_boundary_values(
          reference, dofs, boundary::far_field, shift, c);
        VectorTools::interpolate_boundary_values(
          reference,
          dofs,
          boundary::axis,
          Functions::ZeroFunction<2>(2),
          c,
          ComponentMask(std::vector<bool>{true, false}));
        c.close();
      }

      void
      cell_matrix(const FEValues<2> &fev, FullMatrix<double> &A)
      {
        const unsigned int n       = fev.dofs_per_cell;
        double             measure = 0.;
        for (const unsigned int q : fev.quadrature_point_indices())
          measure += fev.JxW(q);
        const double kappa = 1. / measure;
        A                  = 0.;
        const FEValuesExtractors::Vector d(0);
        for (const unsigned int q : fev.quadrature_point_indices())
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              A(i, j) +=
                kappa *
                scalar_product(fev[d].gradient(i, q), fev[d].gradient(j, q)) *
                fev.JxW(q);
      }
    } // namespace

    MeshMotion::MeshMotion(const parallel::distributed::Triangulation<2> &tria,
                           const std::string &direct_solver)
      : tria(tria)
      , comm(tria.get_communicator())
      , fe(FE_Q<2>(2), 2)
      , dofs(tria)
      , reference(2)
    {
      dofs.distribute_dofs(fe);
      owned = dofs.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      AffineConstraints<double> c;
      make_constraints(
        dofs, reference, relevant, Functions::ZeroFunction<2>(2), 0., c);
      DynamicSparsityPattern dsp(relevant);
      DoFTools::make_sparsity_pattern(dofs, dsp, c, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
      matrix.reinit(owned, owned, dsp, comm);

      const QGauss<2>    quadrature(3);
      FEValues<2>        fev(reference,
                      fe,
                      quadrature,
                      update_gradients | update_JxW_values);
      FullMatrix<double> A(fe.dofs_per_cell, fe.dofs_per_cell);
      std::vector<types::global_dof_index> indices(fe.dofs_per_cell);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fev.reinit(cell);
            cell_matrix(fev, A);
            cell->get_dof_indices(indices);
            c.distribute_local_to_global(A, indices, matrix);
          }
      matrix.compress(VectorOperation::add);
      solver = std::make_unique<TrilinosWrappers::SolverDirect>(
        solver_control,
        TrilinosWrappers::SolverDirect::AdditionalData(false, direct_solver));
      solver->initialize(matrix);

      displacement_ghosted.reinit(owned, relevant, comm);
      {
        const Functions::IdentityFunction<2> identity;
        TrilinosWrappers::MPI::Vector        curved(owned, comm),
          straight(owned, comm);
        VectorTools::interpolate(reference, dofs, identity, curved);
        VectorTools::interpolate(MappingQ<2>(1), dofs, identity, straight);
        curvature_offset.reinit(owned, comm);
        add_owned(1., curved, curvature_offset);
        add_owned(-1., straight, curvature_offset);
      }
      mapping_vector.reinit(owned, relevant, comm);
      mapping_vector = curvature_offset;
      eulerian =
        std::make_unique<MappingQEulerian<2, TrilinosWrappers::MPI::Vector>>(
          2, dofs, mapping_vector);
    }

    TrilinosWrappers::MPI::Vector
    MeshMotion::new_vector() const
    {
      return TrilinosWrappers::MPI::Vector(owned, comm);
    }

    void
    MeshMotion::set_displacement(const TrilinosWrappers::MPI::Vector &d)
    {
      TrilinosWrappers::MPI::Vector d_owned(owned, comm);
      add_owned(1., d, d_owned);
      displacement_ghosted = d_owned;
      add_owned(1., curvature_offset, d_owned);
      mapping_vector = d_owned;
    }

    void
    MeshMotion::update(const Function<2> &interface_displacement,
                       const double       shift_z)
    {
      AffineConstraints<double> c;
      make_constraints(
        dofs, reference, relevant, interface_displacement, shift_z, c);
      // Only the right-hand side changes: the boundary values enter through
      // the cell matrices (the condensed matrix is the one factorised).
      TrilinosWrappers::MPI::Vector rhs(owned, comm), d(owned, comm);
      const QGauss<2>               quadrature(3);
      FEValues<2>                   fev(reference,
                      fe,
                      quadrature,
                      update_gradients | update_JxW_values);
      FullMatrix<double>            A(fe.dofs_per_cell, fe.dofs_per_cell);
      Vector<double>                zero(fe.dofs_per_cell);
      std::vector<types::global_dof_index> indices(fe.dofs_per_cell);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(indices);
            // Cells without an inhomogeneous constraint contribute nothing.
            bool inhomogeneous = false;
            for (const auto i : indices)
              inhomogeneous =
                inhomogeneous || c.is_inhomogeneously_constrained(i);
            if (!inhomogeneous)
              continue;
            fev.reinit(cell);
            cell_matrix(fev, A);
            c.distribute_local_to_global(zero, indices, rhs, A);
          }
      rhs.compress(VectorOperation::add);
      solver->solve(d, rhs);
      c.distribute(d);
      set_displacement(d);
    }

    double
    MeshMotion::enclosed_volume() const
    {
      // V = (1/3) int X.n_b dA = (2 pi / 3) int x X.n_b ds, n_b = -n_domain.
      const QGauss<1> quadrature(4);
      FEFaceValues<2> fev(*eulerian,
                          fe,
                          quadrature,
                          update_quadrature_points | update_normal_vectors |
                            update_JxW_values);
      double          V = 0.;
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          fev.reinit(cell, f);
          for (const unsigned int q : fev.quadrature_point_indices())
            {
              const Point<2> &X = fev.quadrature_point(q);
              V -= X[0] * (X * fev.normal_vector(q)) * fev.JxW(q);
            }
        });
      return 2. * numbers::PI / 3. * Utilities::MPI::sum(V, comm);
    }

    double
    MeshMotion::min_jacobian_ratio() const
    {
      const QGaussLobatto<2> quadrature(3);
      FEValues<2>            ref(reference, fe, quadrature, update_JxW_values);
      FEValues<2>            def(*eulerian, fe, quadrature, update_JxW_values);
      double                 m = std::numeric_limits<double>::max();
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            ref.reinit(cell);
            def.reinit(cell);
            for (const unsigned int q : ref.quadrature_point_indices())
              m = std::min(m, def.JxW(q) / ref.JxW(q));
          }
      return Utilities::MPI::min(m, comm);
    }
  } // namespace flow
} // namespace mbshell
