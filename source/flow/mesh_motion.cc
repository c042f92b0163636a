#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/flow/boundary_faces.h>
#include <mbshell/flow/direct_factorisation.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/vector_helpers.h>
#include <mbshell/flow/winslow.h>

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

    /// The reference cells' geometry, computed once: the reference never
    /// changes, so both motions assemble from these without a mapping.
    struct MeshMotion::ReferenceCells
    {
      struct Cell
      {
        std::vector<types::global_dof_index> indices;
        double                               weight; // |K|^-stiffening
        std::vector<double>                  JxW;
        std::vector<Tensor<2, 2>>            gradients; // [q * n_dofs + i]
        /// At the 3x3 Gauss-Lobatto points (vertices included), where the
        /// quality monitor looks: no trial mesh may fold there either.
        std::vector<Tensor<2, 2>> check_gradients;
      };
      unsigned int      n_dofs = 0, n_q = 0;
      std::vector<Cell> list;

      const Tensor<2, 2> &
      gradient(const Cell &c, const unsigned int q, const unsigned int i) const
      {
        return c.gradients[q * n_dofs + i];
      }

      /// F = I + grad d at every point of a cell, from the shape gradients
      /// there (Cell::gradients or Cell::check_gradients).
      void
      deformation_gradients(const std::vector<Tensor<2, 2>> &gradients,
                            const dealii::Vector<double>    &d_local,
                            std::vector<Tensor<2, 2>>       &F) const
      {
        F.assign(gradients.size() / n_dofs, unit_symmetric_tensor<2>());
        for (unsigned int q = 0; q < F.size(); ++q)
          for (unsigned int i = 0; i < n_dofs; ++i)
            F[q] += d_local[i] * gradients[q * n_dofs + i];
      }

      /// The Laplace cell matrix weight * int grad phi_i : grad phi_j.
      void
      laplace_matrix(const Cell &c, FullMatrix<double> &A) const
      {
        A = 0.;
        for (unsigned int q = 0; q < n_q; ++q)
          for (unsigned int i = 0; i < n_dofs; ++i)
            for (unsigned int j = 0; j < n_dofs; ++j)
              A(i, j) += c.weight *
                         scalar_product(gradient(c, q, i), gradient(c, q, j)) *
                         c.JxW[q];
      }
    };

    MeshMotion::MeshMotion(const parallel::distributed::Triangulation<2> &tria,
                           const MeshMotionType                           type,
                           const double       stiffening,
                           const std::string &direct_solver,
                           const double       winslow_tolerance)
      : tria(tria)
      , comm(tria.get_communicator())
      , type(type)
      , stiffening(stiffening)
      , direct_solver(direct_solver)
      , winslow_tolerance(winslow_tolerance)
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
      DynamicSparsityPattern dsp(relevant);
      DoFTools::make_sparsity_pattern(dofs, dsp, homogeneous, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
      matrix.reinit(owned, owned, dsp, comm);
      if (type == MeshMotionType::winslow)
        {
          hessian.reinit(owned, owned, dsp, comm);
          hessian_factors =
            std::make_unique<DirectFactorisation>(direct_solver);
        }

      const QGauss<2>        quadrature(3);
      const QGaussLobatto<2> check_points(3);
      FEValues<2>            fev(reference,
                      fe,
                      quadrature,
                      update_gradients | update_JxW_values);
      FEValues<2> check_fev(reference, fe, check_points, update_gradients);
      cells->n_dofs = fe.dofs_per_cell;
      cells->n_q    = quadrature.size();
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
              }
            for (const unsigned int q : check_fev.quadrature_point_indices())
              for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
                c.check_gradients.push_back(
                  check_fev[displacement].gradient(i, q));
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
      add_owned(1., curvature_offset, d_owned);
      mapping_vector = d_owned;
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
      if (type == MeshMotionType::winslow)
        {
          winslow_solve(c);
          return;
        }
      Vector d;
      harmonic_extension(c, d);
      set_displacement(d);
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
    MeshMotion::correct(const InterfaceDisplacement &interface_displacement,
                        const double                 shift_z)
    {
      if (type == MeshMotionType::laplace)
        {
          // The Laplace extension is linear: the same mesh as update().
          update(interface_displacement, shift_z);
          return;
        }
      const AffineConstraints<double> c =
        boundary_data(interface_displacement, shift_z);
      Vector d;
      harmonic_extension(
        boundary_increment(c, displacement_ghosted, 1., displacement_ghosted),
        d);
      add_owned(1., displacement_ghosted, d);
      set_displacement(d);
      ++total_corrections;
    }

    void
    MeshMotion::winslow_solve(const AffineConstraints<double> &c)
    {
      // The boundary data move from those of the current displacement
      // (d_start) to those of c in load steps s in (0, 1]; each step starts
      // from the last valid minimiser plus the Laplace extension of the
      // change of the boundary data.
      const Vector d_start = displacement_ghosted;
      Vector       current(owned, comm), ghosted(owned, relevant, comm);
      add_owned(1., d_start, current);
      double       s = 0., ds = 1.;
      const double smallest_load_step = 1. / 1024.;
      unsigned int load_steps         = 0;
      while (s < 1.)
        {
          const double s_next = std::min(1., s + ds);
          ghosted             = current;
          Vector guess;
          harmonic_extension(boundary_increment(c, d_start, s_next, ghosted),
                             guess);
          add_owned(1., current, guess);
          if (winslow_newton(guess))
            {
              current = guess;
              s       = s_next;
              ds      = std::min(1., 2. * ds);
              ++load_steps;
            }
          else
            {
              ds *= 0.5;
              if (ds < smallest_load_step)
                {
                  set_displacement(current);
                  std::ostringstream msg;
                  msg << "mesh motion: the Winslow iteration failed for the "
                         "new boundary position after "
                      << load_steps << " load steps (reached " << s
                      << " of the change; a load step below "
                      << smallest_load_step
                      << " would fold a cell): the boundary deformation is "
                         "too large for one mesh";
                  throw SolverFailure(msg.str());
                }
            }
        }
      set_displacement(current);
    }

    bool
    MeshMotion::winslow_newton(Vector &d_owned)
    {
      const double       tolerance      = winslow_tolerance;
      const unsigned int max_iterations = 30;
      Vector             d(owned, relevant, comm), trial(owned, relevant, comm);
      d        = d_owned;
      double E = winslow_energy(d);
      if (!std::isfinite(E))
        return false;
      Vector residual(owned, comm), update(owned, comm),
        trial_owned(owned, comm);
      double previous_norm = std::numeric_limits<double>::infinity();
      bool   fresh         = false;
      for (unsigned int it = 0; it < max_iterations; ++it)
        {
          if (!hessian_current)
            {
              assemble_winslow(d, residual, true);
              hessian_factors->factorise(hessian);
              hessian_current = true;
              fresh           = true;
              ++total_factorisations;
            }
          else
            assemble_winslow(d, residual, false);
          ++total_newton_iterations;
          residual *= -1.;
          hessian_factors->solve(update, residual);
          homogeneous.distribute(update);
          const double norm  = update.linfty_norm();
          const double slope = -(residual * update); // gradient . update
          if (norm <= tolerance)
            {
              add_owned(1., update, d_owned);
              return true;
            }
          // Backtracking (Armijo) on the energy, which is infinite for a
          // folded quadrature point; the round-off allowance lets the full
          // step through once the energy change is below it.
          double alpha    = 1.;
          bool   accepted = false;
          for (unsigned int k = 0; slope < 0. && k < 30; ++k)
            {
              trial_owned = d_owned;
              add_owned(alpha, update, trial_owned);
              trial            = trial_owned;
              const double E_t = winslow_energy(trial);
              if (std::isfinite(E_t) &&
                  E_t <= E + 1e-4 * alpha * slope + 1e-13 * std::abs(E))
                {
                  accepted = true;
                  E        = E_t;
                  break;
                }
              alpha *= 0.5;
            }
          if (!accepted)
            {
              if (fresh)
                return false;
              hessian_current = false; // retry with the exact Hessian
              continue;
            }
          d_owned = trial_owned;
          d       = d_owned;
          // A lagged Hessian that contracts slowly is refreshed.
          if (alpha < 1. || alpha * norm > 0.25 * previous_norm)
            hessian_current = false;
          previous_norm = alpha * norm;
          fresh         = false;
        }
      return false;
    }

    void
    MeshMotion::assemble_winslow(const Vector &d,
                                 Vector       &residual,
                                 const bool    with_matrix)
    {
      const unsigned int        n = cells->n_dofs;
      FullMatrix<double>        A(n, n);
      dealii::Vector<double>    r(n), d_local(n);
      std::vector<Tensor<2, 2>> F, DG(n);
      residual.reinit(owned, comm);
      if (with_matrix)
        hessian = 0.;
      for (const auto &cell : cells->list)
        {
          for (unsigned int i = 0; i < n; ++i)
            d_local[i] = d[cell.indices[i]];
          cells->deformation_gradients(cell.gradients, d_local, F);
          A = 0.;
          r = 0.;
          for (unsigned int q = 0; q < cells->n_q; ++q)
            {
              const double       w = cell.weight * cell.JxW[q];
              const Tensor<2, 2> P = winslow::stress(F[q]);
              for (unsigned int i = 0; i < n; ++i)
                r[i] += w * scalar_product(P, cells->gradient(cell, q, i));
              if (!with_matrix)
                continue;
              // The tangent is linear in the direction: apply it to the
              // shape gradients once each.
              for (unsigned int j = 0; j < n; ++j)
                DG[j] =
                  winslow::stress_derivative(F[q], cells->gradient(cell, q, j));
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  A(i, j) +=
                    w * scalar_product(cells->gradient(cell, q, i), DG[j]);
            }
          if (with_matrix)
            homogeneous.distribute_local_to_global(
              A, r, cell.indices, hessian, residual);
          else
            homogeneous.distribute_local_to_global(r, cell.indices, residual);
        }
      residual.compress(VectorOperation::add);
      if (with_matrix)
        hessian.compress(VectorOperation::add);
    }

    double
    MeshMotion::winslow_energy(const Vector &d) const
    {
      const unsigned int        n = cells->n_dofs;
      dealii::Vector<double>    d_local(n);
      std::vector<Tensor<2, 2>> F;
      double                    E = 0.;
      for (const auto &cell : cells->list)
        {
          for (unsigned int i = 0; i < n; ++i)
            d_local[i] = d[cell.indices[i]];
          cells->deformation_gradients(cell.check_gradients, d_local, F);
          for (const auto &F_check : F)
            if (!(determinant(F_check) > 0.))
              E = std::numeric_limits<double>::infinity();
          cells->deformation_gradients(cell.gradients, d_local, F);
          for (unsigned int q = 0; q < cells->n_q; ++q)
            E += cell.weight * cell.JxW[q] * winslow::energy_density(F[q]);
        }
      return Utilities::MPI::sum(E, comm);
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
      // det(dx/dX) = det(I + grad_X d) at the points quality() looks at, from
      // the cached reference gradients (no mapping: this runs after every
      // mesh update).
      const unsigned int        n = cells->n_dofs;
      dealii::Vector<double>    d_local(n);
      std::vector<Tensor<2, 2>> F;
      double                    m = std::numeric_limits<double>::max();
      for (const auto &cell : cells->list)
        {
          for (unsigned int i = 0; i < n; ++i)
            d_local[i] = displacement_ghosted[cell.indices[i]];
          cells->deformation_gradients(cell.check_gradients, d_local, F);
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
      FEValues<2>            def(*eulerian, fe, quadrature, update_jacobians);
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
  } // namespace flow
} // namespace mbshell
