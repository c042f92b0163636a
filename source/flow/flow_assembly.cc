#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/navier_stokes.h>

#include "assembly_terms.h"
#include "cell_local_indices.h"

// The local assembly of the flow, term by term: the cell term (ALE
// Navier-Stokes with the hoop terms) and the far-field face load
// (assembly_terms.h), the coupled volume term of the potential correction,
// the coupling's own equations in the rows of its unknowns, and the block
// preconditioner's matrices.

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using TrilinosWrappers::MPI::Vector;

    void
    AxisymmetricNavierStokes::add_far_field_volume_jacobian(
      const dealii::Vector<double>               &load,
      const std::vector<types::global_dof_index> &indices,
      const double                                weight,
      const dealii::Vector<double>               &volume_gradient,
      TrilinosWrappers::SparseMatrix             &jacobian) const
    {
      // d(-P_far load_i)/dY_j = -weight dV/dY_j load_i, unconstrained rows.
      const unsigned int                   m = volume_gradient.size();
      std::vector<types::global_dof_index> columns(m);
      std::vector<double>                  values(m);
      for (unsigned int j = 0; j < m; ++j)
        columns[j] = extra_offset() + j;
      for (unsigned int i = 0; i < load.size(); ++i)
        if (load(i) != 0. && !homogeneous.is_constrained(indices[i]))
          {
            // rhs = -R: the Jacobian of R is + weight dV_j load_i.
            for (unsigned int j = 0; j < m; ++j)
              values[j] = weight * volume_gradient[j] * load(i);
            jacobian.add(indices[i], m, columns.data(), values.data());
          }
    }

    void
    AxisymmetricNavierStokes::add_extra_terms(
      const FlowStepData             &data,
      const Vector                   &u,
      Vector                         &rhs,
      TrilinosWrappers::SparseMatrix *jacobian) const
    {
      const bool with_jacobian = jacobian != nullptr;
      if (!owns_extra)
        return;
      // The condensed interface rows are a0 G^T r (per radian); the shell's
      // equations E (whole surface) join them as a0 E / (2 pi).
      const unsigned int     m  = coupling->n_extra();
      const auto             n0 = extra_offset();
      const double           a0 = data.bdf[0];
      dealii::Vector<double> Y  = extra_values(u), Ydot(m), E;
      for (unsigned int j = 0; j < m; ++j)
        {
          Ydot[j] = a0 * Y[j];
          for (unsigned int k = 0; k < data.old.size(); ++k)
            Ydot[j] += data.bdf[k + 1] * (*data.old[k])[n0 + j];
        }
      FullMatrix<double> dE_dY, dE_dYdot;
      coupling->extra_residual(Y,
                               Ydot,
                               data.pressure_gauge,
                               E,
                               with_jacobian ? &dE_dY : nullptr,
                               with_jacobian ? &dE_dYdot : nullptr);
      const double                         scale = a0 / (2. * numbers::PI);
      std::vector<types::global_dof_index> columns(m);
      std::vector<double>                  values(m);
      for (unsigned int j = 0; j < m; ++j)
        columns[j] = n0 + j;
      for (unsigned int i = 0; i < m; ++i)
        {
          rhs[n0 + i] -= scale * E[i];
          if (!with_jacobian)
            continue;
          for (unsigned int j = 0; j < m; ++j)
            values[j] = scale * (dE_dY(i, j) + a0 * dE_dYdot(i, j));
          jacobian->add(n0 + i, m, columns.data(), values.data());
        }
    }


    void
    AxisymmetricNavierStokes::add_block_matrices(
      const FEValues<2>                          &fev,
      const FullMatrix<double>                   &A,
      const std::vector<types::global_dof_index> &indices,
      SystemMatrices                             &m) const
    {
      const unsigned int                   n = fe.dofs_per_cell;
      std::vector<unsigned int>            u_local, p_local;
      std::vector<types::global_dof_index> u_global, p_global;
      for (unsigned int i = 0; i < n; ++i)
        if (fe.system_to_component_index(i).first < 2)
          {
            u_local.push_back(i);
            u_global.push_back(indices[i]);
          }
        else
          {
            p_local.push_back(i);
            p_global.push_back(indices[i] - m.n_velocity);
          }
      FullMatrix<double> A_uu(u_local.size(), u_local.size());
      for (unsigned int i = 0; i < u_local.size(); ++i)
        for (unsigned int j = 0; j < u_local.size(); ++j)
          A_uu(i, j) = A(u_local[i], u_local[j]);
      velocity_block_constraints.distribute_local_to_global(A_uu,
                                                            u_global,
                                                            m.velocity_block);
      const FEValuesExtractors::Scalar pressure(2);
      FullMatrix<double>               M(p_local.size(), p_local.size()),
        K(p_local.size(), p_local.size());
      for (const unsigned int q : fev.quadrature_point_indices())
        {
          const double w = fev.quadrature_point(q)[0] * fev.JxW(q);
          for (unsigned int i = 0; i < p_local.size(); ++i)
            for (unsigned int j = 0; j < p_local.size(); ++j)
              {
                M(i, j) += w * fev[pressure].value(p_local[i], q) *
                           fev[pressure].value(p_local[j], q);
                K(i, j) += w * (fev[pressure].gradient(p_local[i], q) *
                                fev[pressure].gradient(p_local[j], q));
              }
        }
      // A small mass shift keeps K_p regular when the far field carries a
      // velocity condition (no Dirichlet pressure dofs).
      K.add(1e-6, M);
      m.pressure_mass.add(p_global, M);
      pressure_laplace_constraints.distribute_local_to_global(
        K, p_global, m.pressure_laplace);
    }

    const CellLocalIndices *
    AxisymmetricNavierStokes::cell_local_indices(const Vector &v) const
    {
      if (!flow_indices)
        flow_indices = std::make_unique<CellLocalIndices>();
      return flow_indices->prepare(dofs, v, true) ? flow_indices.get() :
                                                    nullptr;
    }

    void
    AxisymmetricNavierStokes::assemble(const FlowStepData              &data,
                                       const Vector                    &u,
                                       const AffineConstraints<double> &c,
                                       Vector                          &rhs,
                                       SystemMatrices *matrices,
                                       const bool interface_cells_only) const
    {
      // The cells that hold an interface dof: those with a vertex on it.
      std::vector<bool> interface_vertex;
      if (interface_cells_only)
        {
          interface_vertex.assign(tria.n_vertices(), false);
          for (const auto &cell : tria.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == boundary::interface)
                for (const unsigned int v : cell->face(f)->vertex_indices())
                  interface_vertex[cell->face(f)->vertex_index(v)] = true;
        }
      const auto at_interface = [&](const auto &cell) {
        for (const unsigned int v : cell->vertex_indices())
          if (interface_vertex[cell->vertex_index(v)])
            return true;
        return false;
      };
      const bool      with_jacobian = matrices != nullptr;
      const bool      with_blocks = with_jacobian && matrices->assemble_blocks;
      const QGauss<2> quadrature(3);
      const Mapping<2> &mapping = mesh.mapping();
      const auto       &mesh_fe = mesh.dof_handler().get_fe();
      FEValues<2>       fev(mapping,
                      fe,
                      quadrature,
                      update_values | update_gradients |
                        update_quadrature_points | update_JxW_values);
      // The mesh velocity's shape values at the quadrature points do not
      // depend on the mapping: tabulated once, no second FEValues::reinit.
      const unsigned int n_mesh = mesh_fe.dofs_per_cell;
      FullMatrix<double> mesh_values(quadrature.size() * 2, n_mesh);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        for (unsigned int k = 0; k < n_mesh; ++k)
          for (unsigned int c = 0; c < 2; ++c)
            mesh_values(2 * q + c, k) =
              mesh_fe.shape_value_component(k, quadrature.point(q), c);
      dealii::Vector<double>           mesh_local(n_mesh);
      const NavierStokesCellTerm       cell_term(fe, prm.Re);
      FarFieldPressureTerm             far_field_term(mapping, fe);
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(2);
      const unsigned int     n = fe.dofs_per_cell, nq = quadrature.size();
      FullMatrix<double>     A(n, n);
      dealii::Vector<double> b(n);
      std::vector<double>    u_local(n), ut_local(n);
      std::vector<types::global_dof_index> indices(n);
      CellFields                           fields(nq);
      const double a0 = data.bdf.empty() ? 0. : data.bdf[0];
      // The far-field pressure, with the coupled volume term if any.
      dealii::Vector<double> volume_gradient;
      double P_far = data.far_field_pressure - data.pressure_gauge;
      if (coupling && data.far_field_volume_weight != 0.)
        P_far += data.far_field_volume_weight *
                 coupling->volume(extra_values(u), &volume_gradient);

      if (with_jacobian)
        matrices->jacobian = 0.;
      if (with_blocks)
        for (auto *m : {&matrices->velocity_block,
                        &matrices->pressure_mass,
                        &matrices->pressure_laplace})
          *m = 0.;
      rhs = 0.;
      // The cell values of u, the old levels and the mesh velocity from the
      // local arrays where they share the layout of the indices.
      const CellLocalIndices *local = cell_local_indices(u);
      for (const Vector *old : data.old)
        if (local && !flow_indices->prepare(dofs, *old, false))
          local = nullptr;
      if (!mesh_indices)
        mesh_indices = std::make_unique<CellLocalIndices>();
      const CellLocalIndices *mesh_local_indices =
        data.mesh_velocity && mesh_indices->prepare(mesh.dof_handler(),
                                                    *data.mesh_velocity,
                                                    true) ?
          mesh_indices.get() :
          nullptr;
      std::vector<double>                  old_local(n);
      std::vector<types::global_dof_index> mesh_dof_indices(n_mesh);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned() &&
            (!interface_cells_only || at_interface(cell)))
          {
            fev.reinit(cell);
            // The cell's values of u and of the BDF combination u_t, read
            // once (FEValues would read and allocate them per call).
            cell->get_dof_indices(indices);
            const unsigned int index = cell->active_cell_index();
            CellLocalIndices::read(local, u, index, indices, u_local.data());
            for (unsigned int i = 0; i < n; ++i)
              ut_local[i] = a0 * u_local[i];
            for (unsigned int k = 0; k < data.old.size(); ++k)
              {
                CellLocalIndices::read(
                  local, *data.old[k], index, indices, old_local.data());
                for (unsigned int i = 0; i < n; ++i)
                  ut_local[i] += data.bdf[k + 1] * old_local[i];
              }
            fev[velocity].get_function_values_from_local_dof_values(u_local,
                                                                    fields.u);
            fev[velocity].get_function_gradients_from_local_dof_values(
              u_local, fields.grad_u);
            fev[pressure].get_function_values_from_local_dof_values(u_local,
                                                                    fields.p);
            fev[velocity].get_function_values_from_local_dof_values(ut_local,
                                                                    fields.u_t);
            for (unsigned int q = 0; q < nq; ++q)
              fields.w[q] = Tensor<1, 2>();
            if (data.mesh_velocity)
              {
                // The global indices only where the local array cannot
                // be read.
                if (!mesh_local_indices)
                  {
                    const typename DoFHandler<2>::active_cell_iterator
                      mesh_cell(&tria,
                                cell->level(),
                                cell->index(),
                                &mesh.dof_handler());
                    mesh_cell->get_dof_indices(mesh_dof_indices);
                  }
                CellLocalIndices::read(mesh_local_indices,
                                       *data.mesh_velocity,
                                       index,
                                       mesh_dof_indices,
                                       mesh_local.begin());
                for (unsigned int q = 0; q < nq; ++q)
                  for (unsigned int c = 0; c < 2; ++c)
                    for (unsigned int k = 0; k < n_mesh; ++k)
                      fields.w[q][c] +=
                        mesh_values(2 * q + c, k) * mesh_local[k];
              }

            A = 0.;
            b = 0.;
            cell_term.assemble(
              fev, fields, a0, with_jacobian ? &A : nullptr, b);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == boundary::far_field &&
                  (!data.far_field_velocity || data.far_field_inflow_only))
                {
                  const dealii::Vector<double> &far_field_load =
                    far_field_term.load(cell, f);
                  b.add(-P_far, far_field_load);
                  if (with_jacobian && data.far_field_volume_weight != 0. &&
                      &c == &homogeneous)
                    add_far_field_volume_jacobian(far_field_load,
                                                  indices,
                                                  data.far_field_volume_weight,
                                                  volume_gradient,
                                                  matrices->jacobian);
                }
            if (with_blocks)
              add_block_matrices(fev, A, indices, *matrices);
            if (with_jacobian)
              c.distribute_local_to_global(
                A, b, indices, matrices->jacobian, rhs);
            else
              c.distribute_local_to_global(b, indices, rhs);
          }
      // The coupling's own equations belong to the condensed system only.
      if (coupling && &c == &homogeneous)
        add_extra_terms(data,
                        u,
                        rhs,
                        with_jacobian ? &matrices->jacobian : nullptr);
      if (with_jacobian)
        matrices->jacobian.compress(VectorOperation::add);
      if (with_blocks)
        for (auto *m : {&matrices->velocity_block,
                        &matrices->pressure_mass,
                        &matrices->pressure_laplace})
          m->compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);
    }


    void
    AxisymmetricNavierStokes::residual_and_jacobian_action(
      const FlowStepData &data,
      const Vector       &u,
      const Vector       &v,
      Vector             &minus_R,
      Vector             *Jv) const
    {
      minus_R.reinit(owned, comm);
      if (!Jv)
        {
          assemble(data, u, homogeneous, minus_R, nullptr);
          return;
        }
      SystemMatrices m; // the Jacobian's sparsity, no block matrices
      m.jacobian.copy_from(matrices.jacobian);
      assemble(data, u, homogeneous, minus_R, &m);
      Jv->reinit(owned, comm);
      m.jacobian.vmult(*Jv, v);
    }

    Vector
    AxisymmetricNavierStokes::weak_residual(const FlowStepData &data,
                                            const Vector       &solution) const
    {
      // The residual without constraints keeps the interface rows (the
      // reactions).
      AffineConstraints<double> none;
      none.close();
      Vector r(owned, comm);
      assemble(data, solution, none, r, nullptr, true);
      return r;
    }
  } // namespace flow
} // namespace mbshell
