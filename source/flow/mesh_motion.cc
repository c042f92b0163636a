#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <Epetra_BlockMap.h>
#include <Epetra_Vector.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/flow/boundary_faces.h>
#include <mbshell/flow/direct_factorisation.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/laplace_motion.h>
#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/vector_helpers.h>
#include <mbshell/flow/winslow_motion.h>

#include "reference_cells.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      /// A point -> vector callable as a 2-component Function.
      class FunctionFromTensor : public Function<2>
      {
      public:
        explicit FunctionFromTensor(const MeshMotion::InterfaceDisplacement &d)
          : Function<2>(2)
          , d(d)
        {
        }
        double
        value(const Point<2> &X, const unsigned int c) const override
        {
          return d(X)[c];
        }

      private:
        const MeshMotion::InterfaceDisplacement &d;
      };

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

      /// sigma_max / sigma_min of a 2x2 matrix (infinite if singular or
      /// inverted).
      double
      condition_number(const Tensor<2, 2> &M)
      {
        const double det = determinant(M);
        if (!(det > 0.))
          return std::numeric_limits<double>::infinity();
        const double A    = scalar_product(M, M);
        const double root = std::sqrt(std::max(0., A * A - 4. * det * det));
        return std::sqrt((A + root) / std::max(A - root, 1e-300));
      }
    } // namespace

    MeshMotion::MeshMotion(const parallel::distributed::Triangulation<2> &tria,
                           const double       stiffening,
                           const std::string &direct_solver)
      : tria(tria)
      , comm(tria.get_communicator())
      , stiffening(stiffening)
      , direct_solver(direct_solver)
      , fe(FE_Q<2>(2), 2)
      , dofs(tria)
      , reference(2)
      , cells(std::make_unique<ReferenceCells>())
    {
      dofs.distribute_dofs(fe);
      owned = dofs.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      make_constraints(dofs,
                       reference,
                       relevant,
                       Functions::ZeroFunction<2>(2),
                       0.,
                       homogeneous);
      sparsity.reinit(relevant.size(), relevant.size(), relevant);
      DoFTools::make_sparsity_pattern(dofs, sparsity, homogeneous, false);
      SparsityTools::distribute_sparsity_pattern(sparsity,
                                                 owned,
                                                 comm,
                                                 relevant);
      matrix.reinit(owned, owned, sparsity, comm);

      const QGauss<2>        quadrature(3);
      const QGaussLobatto<2> check_points(3);
      FEValues<2>            fev(reference,
                      fe,
                      quadrature,
                      update_gradients | update_JxW_values);
      FEValues<2> check_fev(reference, fe, check_points, update_gradients);
      cells->n_dofs = fe.dofs_per_cell;
      cells->n_q    = quadrature.size();
      cells->n_base = fe.base_element(0).dofs_per_cell;
      for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
        {
          cells->component.push_back(fe.system_to_component_index(i).first);
          cells->base.push_back(fe.system_to_component_index(i).second);
        }
      // A dof of component 0 for each base function, whose row is that
      // function's gradient.
      std::vector<unsigned int> first_dof(cells->n_base);
      for (unsigned int i = fe.dofs_per_cell; i-- > 0;)
        if (cells->component[i] == 0)
          first_dof[cells->base[i]] = i;
      const FEValuesExtractors::Vector displacement(0);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fev.reinit(cell);
            check_fev.reinit(cell);
            ReferenceCells::Cell c;
            c.indices.resize(fe.dofs_per_cell);
            cell->get_dof_indices(c.indices);
            double measure = 0.;
            for (const unsigned int q : fev.quadrature_point_indices())
              {
                c.JxW.push_back(fev.JxW(q));
                measure += fev.JxW(q);
                for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
                  c.gradients.push_back(fev[displacement].gradient(i, q));
                for (const unsigned int i : first_dof)
                  c.rows.push_back(fev[displacement].gradient(i, q)[0]);
              }
            for (const unsigned int q : check_fev.quadrature_point_indices())
              for (const unsigned int i : first_dof)
                c.check_rows.push_back(check_fev[displacement].gradient(i, q)[0]);
            c.weight = std::pow(measure, -stiffening);
            cells->list.push_back(std::move(c));
          }

      FullMatrix<double> A(fe.dofs_per_cell, fe.dofs_per_cell);
      for (const auto &c : cells->list)
        {
          cells->laplace_matrix(c, A);
          homogeneous.distribute_local_to_global(A, c.indices, matrix);
        }
      matrix.compress(VectorOperation::add);
      laplace_factors = std::make_unique<DirectFactorisation>(direct_solver);
      laplace_factors->factorise(matrix);

      displacement_ghosted.reinit(owned, relevant, comm);
      {
        const Functions::IdentityFunction<2> identity;
        Vector                               curved(owned, comm);
        VectorTools::interpolate(reference, dofs, identity, curved);
        Vector curved_ghosted(owned, relevant, comm);
        curved_ghosted = curved;
        // FE_Q(2) numbers its support points as MappingQ(2) does (vertices,
        // lines, interior); dof i is component c of support point k.
        const unsigned int n_support = cells->n_base;
        const Epetra_BlockMap &map = displacement_ghosted.trilinos_vector().Map();
        support_map = std::make_unique<Epetra_BlockMap>(map);
        for (auto &c : cells->list)
          for (const auto i : c.indices)
            c.local_indices.push_back(
              map.LID(static_cast<TrilinosWrappers::types::int_type>(i)));
        support_reference.assign(tria.n_active_cells() * n_support, Point<2>());
        support_local_indices.assign(2 * support_reference.size(), -1);
        std::vector<types::global_dof_index> indices(fe.dofs_per_cell);
        for (const auto &cell : dofs.active_cell_iterators())
          if (!cell->is_artificial())
            {
              cell->get_dof_indices(indices);
              const std::size_t first = cell->active_cell_index() * n_support;
              for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
                {
                  const auto [c, k] = fe.system_to_component_index(i);
                  support_reference[first + k][c] = curved_ghosted[indices[i]];
                  support_local_indices[2 * (first + k) + c] =
                    map.LID(static_cast<TrilinosWrappers::types::int_type>(
                      indices[i]));
                }
            }
      }
      moved = std::make_unique<MappingQCache<2>>(2);
      refresh_mapping();
    }

    const Epetra_Vector &
    MeshMotion::local_displacement() const
    {
      const Epetra_Vector &d = *displacement_ghosted.trilinos_vector()(0);
      AssertThrow(d.Map().SameAs(*support_map), ExcInternalError());
      return d;
    }

    void
    MeshMotion::refresh_mapping()
    {
      const Epetra_Vector &d         = local_displacement();
      const unsigned int   n_support = cells->n_base;
      moved->initialize(
        tria, [&](const typename Triangulation<2>::cell_iterator &cell) {
          std::vector<Point<2>> points(n_support);
          if (cell->is_active() && !cell->is_artificial())
            {
              const std::size_t first = cell->active_cell_index() * n_support;
              for (unsigned int k = 0; k < n_support; ++k)
                {
                  const int *lid = &support_local_indices[2 * (first + k)];
                  points[k]      = support_reference[first + k] +
                              Tensor<1, 2>({d[lid[0]], d[lid[1]]});
                }
              return points;
            }
          // Cells no FEValues sees here (parents, artificial): straight.
          Point<2> centre;
          for (const unsigned int v : cell->vertex_indices())
            {
              points[v] = cell->vertex(v);
              centre += cell->vertex(v) / 4.;
            }
          for (const unsigned int l : cell->line_indices())
            points[4 + l] = cell->line(l)->center();
          points[8] = centre;
          return points;
        });
    }

    MeshMotion::~MeshMotion() = default;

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
      refresh_mapping();
      boundary_known = false;
    }

    void
    MeshMotion::remember_boundary(const dealii::Vector<double> &Y,
                                  const double                  shift)
    {
      boundary_known = true;
      boundary_Y     = Y;
      boundary_shift = shift;
    }

    void
    MeshMotion::harmonic_extension(const AffineConstraints<double> &c,
                                   Vector &d_owned) const
    {
      // Only the right-hand side changes: the boundary values enter through
      // the cell matrices (the condensed matrix is the one factorised).
      Vector                 rhs(owned, comm);
      FullMatrix<double>     A(fe.dofs_per_cell, fe.dofs_per_cell);
      dealii::Vector<double> zero(fe.dofs_per_cell);
      for (const auto &cell : cells->list)
        {
          // Cells without an inhomogeneous constraint contribute nothing.
          bool inhomogeneous = false;
          for (const auto i : cell.indices)
            inhomogeneous =
              inhomogeneous || c.is_inhomogeneously_constrained(i);
          if (!inhomogeneous)
            continue;
          cells->laplace_matrix(cell, A);
          c.distribute_local_to_global(zero, cell.indices, rhs, A);
        }
      rhs.compress(VectorOperation::add);
      d_owned.reinit(owned, comm);
      laplace_factors->solve(d_owned, rhs);
      c.distribute(d_owned);
    }

    AffineConstraints<double>
    MeshMotion::boundary_data(
      const InterfaceDisplacement &interface_displacement,
      const double                 shift_z) const
    {
      AffineConstraints<double> c;
      make_constraints(dofs,
                       reference,
                       relevant,
                       FunctionFromTensor(interface_displacement),
                       shift_z,
                       c);
      return c;
    }

    void
    MeshMotion::update(const InterfaceDisplacement &interface_displacement,
                       const double                 shift_z)
    {
      const AffineConstraints<double> c =
        boundary_data(interface_displacement, shift_z);
      ++total_solves;
      move_to(c);
    }

    AffineConstraints<double>
    MeshMotion::boundary_increment(const AffineConstraints<double> &c,
                                   const Vector                    &d_start,
                                   const double                     s,
                                   const Vector &current) const
    {
      AffineConstraints<double> increment;
      increment.reinit(relevant);
      for (const auto &line : c.get_lines())
        {
          increment.add_line(line.index);
          increment.add_entries(line.index, line.entries);
          if (line.entries.empty())
            increment.set_inhomogeneity(line.index,
                                        d_start[line.index] +
                                          s * (line.inhomogeneity -
                                               d_start[line.index]) -
                                          current[line.index]);
        }
      increment.close();
      return increment;
    }

    void
    MeshMotion::follow(const SolutionFollowingMotion &motion,
                       const unsigned int             n_coefficients)
    {
      following      = &motion;
      boundary_known = false;
      column_extensions.clear();
      if (!motion.affine())
        return;
      const dealii::Vector<double> zero(n_coefficients);
      const auto                   offset = [&](const Point<2> &X) {
        return motion.displacement(zero, X);
      };
      harmonic_extension(boundary_data(offset, 0.), offset_extension);
      harmonic_extension(
        boundary_data([](const Point<2> &) { return Tensor<1, 2>(); }, 1.),
        shift_extension);
      dealii::Vector<double> e(n_coefficients);
      for (unsigned int j = 0; j < n_coefficients; ++j)
        {
          e                 = 0.;
          e[j]              = 1.;
          const auto column = [&](const Point<2> &X) {
            return motion.displacement(e, X) - motion.displacement(zero, X);
          };
          column_extensions.emplace_back();
          harmonic_extension(boundary_data(column, 0.),
                             column_extensions.back());
        }
    }

    void
    MeshMotion::update(const dealii::Vector<double> &Y)
    {
      AssertThrow(following, ExcMessage("MeshMotion::follow() first"));
      const double shift = following->shift(Y);
      update([&](const Point<2> &X) { return following->displacement(Y, X); },
             shift);
      remember_boundary(Y, shift);
    }

    double
    MeshMotion::enclosed_volume() const
    {
      // V = (1/3) int X.n_b dA = (2 pi / 3) int x X.n_b ds, n_b = -n_domain.
      const QGauss<1> quadrature(4);
      FEFaceValues<2> fev(*moved,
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
      // det(dx/dX) = det(I + grad_X d) at the points quality() looks at, from
      // the cached reference gradients (no mapping: this runs after every
      // mesh update).
      const unsigned int        n = cells->n_dofs;
      dealii::Vector<double>    d_local(n);
      std::vector<Tensor<2, 2>> F;
      double                    m = std::numeric_limits<double>::max();
      const Epetra_Vector      &d = local_displacement();
      for (const auto &cell : cells->list)
        {
          for (unsigned int i = 0; i < n; ++i)
            d_local[i] = d[cell.local_indices[i]];
          cells->deformation_gradients(cell.check_rows, d_local, F);
          for (const auto &F_check : F)
            m = std::min(m, determinant(F_check));
        }
      return Utilities::MPI::min(m, comm);
    }

    MeshQuality
    MeshMotion::quality() const
    {
      const QGaussLobatto<2> quadrature(3);
      FEValues<2>            ref(reference, fe, quadrature, update_jacobians);
      FEValues<2>            def(*moved, fe, quadrature, update_jacobians);
      MeshQuality            m;
      m.min_jacobian_ratio = std::numeric_limits<double>::max();
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            ref.reinit(cell);
            def.reinit(cell);
            for (const unsigned int q : ref.quadrature_point_indices())
              {
                const Tensor<2, 2> J_ref(ref.jacobian(q));
                const Tensor<2, 2> J_def(def.jacobian(q));
                m.min_jacobian_ratio =
                  std::min(m.min_jacobian_ratio,
                           determinant(J_def) / determinant(J_ref));
                m.max_aspect_ratio =
                  std::max(m.max_aspect_ratio, condition_number(J_def));
                m.max_distortion =
                  std::max(m.max_distortion,
                           condition_number(J_def * invert(J_ref)));
              }
          }
      m.min_jacobian_ratio = Utilities::MPI::min(m.min_jacobian_ratio, comm);
      m.max_aspect_ratio   = Utilities::MPI::max(m.max_aspect_ratio, comm);
      m.max_distortion     = Utilities::MPI::max(m.max_distortion, comm);
      return m;
    }

    std::unique_ptr<MeshMotion>
    make_mesh_motion(const parallel::distributed::Triangulation<2> &tria,
                     const MeshMotionType                           type,
                     const double                                   stiffening,
                     const std::string &direct_solver,
                     const double       winslow_tolerance)
    {
      if (type == MeshMotionType::winslow)
        return std::make_unique<WinslowMotion>(tria,
                                               stiffening,
                                               direct_solver,
                                               winslow_tolerance);
      return std::make_unique<LaplaceMotion>(tria, stiffening, direct_solver);
    }
  } // namespace flow
} // namespace mbshell
