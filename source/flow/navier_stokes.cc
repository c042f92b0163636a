#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/timing.h>
#include <mbshell/flow/boundary_faces.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/navier_stokes.h>
#include <mbshell/flow/newton_stop.h>
#include <mbshell/flow/vector_helpers.h>

#include "cell_local_indices.h"

#include <cmath>
#include <limits>

// The flow system's set-up (dofs, layout with the coupling unknowns,
// sparsity, block structure) and Newton. Constraints: flow_constraints.cc;
// assembly: flow_assembly.cc.

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using TrilinosWrappers::MPI::Vector;

    AxisymmetricNavierStokes::AxisymmetricNavierStokes(
      const parallel::distributed::Triangulation<2> &tria,
      const MeshMotion                              &mesh,
      const FlowParameters                          &parameters,
      const InterfaceCoupling                       *coupling)
      : tria(tria)
      , comm(tria.get_communicator())
      , mesh(mesh)
      , prm(parameters)
      , coupling(coupling)
      , fe(FE_Q<2>(2), 2, FE_Q<2>(1), 1)
      , dofs(tria)
    {
      dofs.distribute_dofs(fe);
      DoFRenumbering::component_wise(dofs);
      // The solution layout: the fluid dofs, then the coupling's unknowns
      // (owned by the last rank, ghosted on all).
      const types::global_dof_index n_fluid = dofs.n_dofs();
      const unsigned int n_extra = coupling ? coupling->n_extra() : 0;
      IndexSet           relevant_fluid;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant_fluid);
      owned    = IndexSet(n_fluid + n_extra);
      relevant = IndexSet(n_fluid + n_extra);
      owned.add_indices(dofs.locally_owned_dofs());
      relevant.add_indices(relevant_fluid);
      if (coupling)
        {
          owns_extra = Utilities::MPI::this_mpi_process(comm) ==
                       Utilities::MPI::n_mpi_processes(comm) - 1;
          if (owns_extra)
            owned.add_range(n_fluid, n_fluid + n_extra);
          relevant.add_range(n_fluid, n_fluid + n_extra);
        }
      far_field_pressure_dofs =
        DoFTools::extract_boundary_dofs(dofs,
                                        fe.component_mask(
                                          FEValuesExtractors::Scalar(2)),
                                        {boundary::far_field});
      pinned_pressure_dof = Utilities::MPI::min(
        far_field_pressure_dofs.n_elements() > 0 ?
          *far_field_pressure_dofs.begin() :
          std::numeric_limits<types::global_dof_index>::max(),
        comm);
      velocity_dofs = DoFTools::extract_dofs(
        dofs, fe.component_mask(FEValuesExtractors::Vector(0)));
      velocity_dofs = velocity_dofs & dofs.locally_owned_dofs();
      // The block of each owned entry, in the vector's local order, for the
      // Newton test in the blocks' own scales.
      owned_block.reserve(owned.n_elements());
      for (const auto i : owned)
        owned_block.push_back(i >= n_fluid                ? shell_block :
                              velocity_dofs.is_element(i) ? velocity_block :
                                                            pressure_block);
      FlowStepData none;
      make_constraints(none);
      DynamicSparsityPattern               dsp(relevant);
      std::vector<types::global_dof_index> cell_indices(fe.dofs_per_cell);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(cell_indices);
            homogeneous.add_entries_local_to_global(cell_indices, dsp, false);
          }
      // The far-field velocity rows depend on the bubble volume through the
      // potential-flow correction.
      if (coupling)
        for_each_boundary_face(dofs,
                               boundary::far_field,
                               [&](const auto &cell, const unsigned int f) {
                                 cell->get_dof_indices(cell_indices);
                                 for (unsigned int i = 0; i < fe.dofs_per_cell;
                                      ++i)
                                   if (fe.system_to_component_index(i).first <
                                         2 &&
                                       fe.has_support_on_face(i, f))
                                     for (unsigned int j = 0; j < n_extra; ++j)
                                       dsp.add(cell_indices[i], n_fluid + j);
                               });
      if (owns_extra) // the shell block is dense (the gas couples all dofs)
        for (unsigned int i = 0; i < n_extra; ++i)
          for (unsigned int j = 0; j < n_extra; ++j)
            dsp.add(n_fluid + i, n_fluid + j);
      SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
      matrices.jacobian.reinit(owned, owned, dsp, comm);
      if (prm.linear_solver == LinearSolverType::block)
        setup_block_matrices();
      linear_solver = make_linear_solver(prm);
    }

    AxisymmetricNavierStokes::~AxisymmetricNavierStokes() = default;

    Vector
    AxisymmetricNavierStokes::new_vector() const
    {
      return Vector(owned, relevant, comm);
    }

    dealii::Vector<double>
    AxisymmetricNavierStokes::extra_values(const Vector &v) const
    {
      dealii::Vector<double> Y(coupling ? coupling->n_extra() : 0);
      for (unsigned int j = 0; j < Y.size(); ++j)
        Y[j] = v[extra_offset() + j];
      return Y;
    }

    void
    AxisymmetricNavierStokes::set_extra_values(const dealii::Vector<double> &Y,
                                               Vector &v) const
    {
      if (owns_extra)
        for (unsigned int j = 0; j < Y.size(); ++j)
          v[extra_offset() + j] = Y[j];
      v.compress(VectorOperation::insert);
    }

    void
    AxisymmetricNavierStokes::setup_block_matrices()
    {
      const std::vector<types::global_dof_index> per_component =
        DoFTools::count_dofs_per_fe_component(dofs);
      matrices.n_velocity       = per_component[0] + per_component[1];
      const IndexSet owned_u    = owned.get_view(0, matrices.n_velocity);
      const IndexSet relevant_u = relevant.get_view(0, matrices.n_velocity);
      const IndexSet owned_p =
        owned.get_view(matrices.n_velocity, dofs.n_dofs());
      const IndexSet relevant_p =
        relevant.get_view(matrices.n_velocity, dofs.n_dofs());
      DynamicSparsityPattern               dsp_u(relevant_u), dsp_p(relevant_p);
      std::vector<types::global_dof_index> indices(fe.dofs_per_cell), u_indices,
        p_indices;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(indices);
            u_indices.clear();
            p_indices.clear();
            for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
              (fe.system_to_component_index(i).first < 2 ? u_indices :
                                                           p_indices)
                .push_back(indices[i]);
            velocity_block_constraints.add_entries_local_to_global(u_indices,
                                                                   dsp_u,
                                                                   false);
            for (auto &i : p_indices)
              i -= matrices.n_velocity;
            for (const auto i : p_indices)
              for (const auto j : p_indices)
                dsp_p.add(i, j);
          }
      SparsityTools::distribute_sparsity_pattern(dsp_u,
                                                 owned_u,
                                                 comm,
                                                 relevant_u);
      SparsityTools::distribute_sparsity_pattern(dsp_p,
                                                 owned_p,
                                                 comm,
                                                 relevant_p);
      matrices.velocity_block.reinit(owned_u, owned_u, dsp_u, comm);
      matrices.pressure_mass.reinit(owned_p, owned_p, dsp_p, comm);
      matrices.pressure_laplace.reinit(owned_p, owned_p, dsp_p, comm);
      // Cahouet-Chabard: the pressure Laplacian carries Dirichlet
      // conditions where the momentum equation has a traction one.
      pressure_laplace_constraints.reinit(relevant_p);
      for (const auto i : far_field_pressure_dofs)
        if (relevant.is_element(i))
          pressure_laplace_constraints.add_line(i - matrices.n_velocity);
      pressure_laplace_constraints.close();
      // Near null space of the velocity block: one constant per
      // component, over the locally owned velocity rows in order.
      matrices.velocity_modes.assign(2,
                                     std::vector<bool>(owned_u.n_elements()));
      for (unsigned int c = 0; c < 2; ++c)
        {
          std::vector<bool> mask(3, false);
          mask[c] = true;
          const IndexSet component =
            DoFTools::extract_dofs(dofs, ComponentMask(mask));
          unsigned int k = 0;
          for (const auto i : owned_u)
            matrices.velocity_modes[c][k++] = component.is_element(i);
        }
      matrices.viscosity = 2. / prm.Re;
      matrices.n_extra   = coupling ? coupling->n_extra() : 0;
    }

    double
    AxisymmetricNavierStokes::relative_update(const Vector &du,
                                              const Vector &u) const
    {
      // Max-norms per block: owned entries in local order, then over ranks.
      std::vector<double> norms(2 * n_blocks, 0.);
      auto                d = du.begin();
      auto                x = u.begin();
      for (const unsigned char b : owned_block)
        {
          norms[b]            = std::max(norms[b], std::abs(*d++));
          norms[n_blocks + b] = std::max(norms[n_blocks + b], std::abs(*x++));
        }
      Utilities::MPI::max(norms, comm, norms);
      return flow::relative_update(
        std::vector<double>(norms.begin(), norms.begin() + n_blocks),
        std::vector<double>(norms.begin() + n_blocks, norms.end()));
    }

    double
    AxisymmetricNavierStokes::scale_to_admissible(const Vector &solution,
                                                  Vector       &du) const
    {
      if (!coupling || !coupling->bounds_steps())
        return 1.;
      Vector du_ghosted(owned, relevant, comm);
      du_ghosted         = du;
      const double alpha = coupling->admissible_step(extra_values(solution),
                                                     extra_values(du_ghosted));
      if (alpha < 1.)
        du *= alpha;
      return alpha;
    }

    NewtonReport
    AxisymmetricNavierStokes::solve(
      const FlowStepData                        &data,
      Vector                                    &solution,
      const std::function<void(const Vector &)> &update_geometry)
    {
      make_constraints(data);
      const double a0 = data.bdf.empty() ? 0. : data.bdf[0];
      linear_solver->new_step(a0);
      Vector u(owned, comm), du(owned, comm), rhs(owned, comm);
      add_owned(1., solution, u);
      boundary_values.distribute(u);
      solution = u;
      NewtonReport report;
      NewtonStop   stop(prm.newton_tolerance,
                      prm.carry_contraction ? carried_contraction : 1.);
      for (unsigned int it = 0; it < prm.max_newton; ++it)
        {
          if (update_geometry)
            update_geometry(solution);
          matrices.assemble_blocks = linear_solver->needs_block_matrices();
          {
            const auto scope = timed_section(timer, "flow assembly");
            assemble(data,
                     solution,
                     homogeneous,
                     rhs,
                     linear_solver->needs_jacobian() ? &matrices : nullptr);
          }
          report.residual = rhs.linfty_norm();
          if (!std::isfinite(report.residual))
            return report;
          {
            const auto scope = timed_section(timer, "flow linear solve");
            report.linear_iterations +=
              linear_solver->solve(matrices, du, rhs, a0);
          }
          homogeneous.distribute(du);
          scale_to_admissible(solution, du);
          u += du;
          solution             = u;
          report.iterations    = it + 1;
          const bool converged = stop.converged(relative_update(du, u));
          if (it > 0)
            carried_contraction = stop.contraction();
          if (converged)
            {
              report.converged = true;
              return report;
            }
        }
      return report;
    }
  } // namespace flow
} // namespace mbshell
