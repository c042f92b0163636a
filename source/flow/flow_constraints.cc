#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/navier_stokes.h>

#include <algorithm>
#include <map>

// The constraints of one step: hanging nodes, no slip on the interface
// (with the mesh velocity, or with the coupling unknowns' BDF derivative),
// a prescribed far-field velocity if any, and the axis.

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    void
    AxisymmetricNavierStokes::add_interface_constraint(
      const FlowStepData                        &data,
      const types::global_dof_index              dof,
      const unsigned int                         component,
      const DoFHandler<2>::active_cell_iterator &cell,
      const Point<2>                            &unit_point)
    {
      // No slip with the shell: u = sum_j w_j dY_j/dt, the BDF derivative
      // split into a0 Y (the constraint's entries) and the history (its
      // inhomogeneity). Without step data (the sparsity pattern) a0 = 1.
      auto it = interface_weights.find(dof);
      if (it == interface_weights.end())
        it = interface_weights
               .emplace(dof,
                        coupling->interface_weights(
                          mesh.reference_mapping().transform_unit_to_real_cell(
                            cell, unit_point),
                          component))
               .first;
      const double a0      = data.bdf.empty() ? 1. : data.bdf[0];
      double       history = 0.;
      for (unsigned int k = 0; k < data.old.size(); ++k)
        for (const auto &[j, w] : it->second)
          history += data.bdf[k + 1] * w * (*data.old[k])[extra_offset() + j];
      for (AffineConstraints<double> *c : {&boundary_values, &homogeneous})
        if (!c->is_constrained(dof))
          {
            c->add_line(dof);
            for (const auto &[j, w] : it->second)
              c->add_entry(dof, extra_offset() + j, a0 * w);
            c->set_inhomogeneity(dof, c == &boundary_values ? history : 0.);
          }
    }


    void
    AxisymmetricNavierStokes::make_constraints(const FlowStepData &data)
    {
      const FEValuesExtractors::Vector velocity(0);
      for (AffineConstraints<double> *c : {&boundary_values, &homogeneous})
        {
          c->clear();
          c->reinit(relevant);
          DoFTools::make_hanging_node_constraints(dofs, *c);
        }
      // No slip with the moving interface: u = w at the interface nodes,
      // copied node by node from the mesh velocity (same Q2 support points).
      const FiniteElement<2> &mesh_fe = mesh.dof_handler().get_fe();
      std::vector<types::global_dof_index> flow_indices(fe.dofs_per_cell),
        mesh_indices(mesh_fe.dofs_per_cell);
      for (const auto &cell : dofs.active_cell_iterators())
        if (!cell->is_artificial() && cell->at_boundary())
          {
            cell->get_dof_indices(flow_indices);
            const typename DoFHandler<2>::active_cell_iterator mesh_cell(
              &tria, cell->level(), cell->index(), &mesh.dof_handler());
            mesh_cell->get_dof_indices(mesh_indices);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
                  {
                    const auto [component, base] =
                      fe.system_to_component_index(i);
                    if (component > 1 || !fe.has_support_on_face(i, f))
                      continue;
                    const types::global_dof_index dof = flow_indices[i];
                    const auto id = cell->face(f)->boundary_id();
                    if (id == boundary::interface && coupling)
                      add_interface_constraint(
                        data, dof, component, cell, fe.unit_support_point(i));
                    else if (id == boundary::interface)
                      {
                        const double w =
                          data.mesh_velocity ?
                            (*data.mesh_velocity)
                              [mesh_indices[mesh_fe.component_to_system_index(
                                component, base)]] :
                            0.;
                        for (AffineConstraints<double> *c :
                             {&boundary_values, &homogeneous})
                          if (!c->is_constrained(dof))
                            {
                              c->add_line(dof);
                              c->set_inhomogeneity(dof,
                                                   c == &boundary_values ? w :
                                                                           0.);
                            }
                      }
                  }
          }
      if (data.far_field_velocity)
        {
          std::map<types::global_dof_index, double> values;
          VectorTools::interpolate_boundary_values(mesh.mapping(),
                                                   dofs,
                                                   {{boundary::far_field,
                                                     data.far_field_velocity}},
                                                   values,
                                                   fe.component_mask(velocity));
          // Inflow only: keep the nodes where the given velocity enters the
          // domain (u.X < 0 on the outer sphere centred at the origin); the
          // rest of the outer sphere keeps the traction condition.
          std::map<types::global_dof_index, Point<2>> points;
          if (data.far_field_inflow_only)
            DoFTools::map_dofs_to_support_points(mesh.mapping(), dofs, points);
          for (const auto &[dof, value] : values)
            {
              if (data.far_field_inflow_only)
                {
                  const Point<2> &X = points.at(dof);
                  if (data.far_field_velocity->value(X, 0) * X[0] +
                        data.far_field_velocity->value(X, 1) * X[1] >=
                      0.)
                    continue;
                }
              for (AffineConstraints<double> *c :
                   {&boundary_values, &homogeneous})
                if (!c->is_constrained(dof))
                  {
                    c->add_line(dof);
                    c->set_inhomogeneity(dof,
                                         c == &boundary_values ? value : 0.);
                  }
            }
          if (!data.far_field_inflow_only)
            {
              // With the velocity given on the whole boundary the pressure
              // is fixed only up to a constant: pin one far-field pressure
              // dof (forces do not depend on the constant).
              if (relevant.is_element(pinned_pressure_dof))
                for (AffineConstraints<double> *c :
                     {&boundary_values, &homogeneous})
                  if (!c->is_constrained(pinned_pressure_dof))
                    c->add_line(pinned_pressure_dof);
            }
        }
      // Axis: no radial velocity (u_z and the pressure are free).
      for (AffineConstraints<double> *c : {&boundary_values, &homogeneous})
        {
          VectorTools::interpolate_boundary_values(
            mesh.mapping(),
            dofs,
            boundary::axis,
            Functions::ZeroFunction<2>(3),
            *c,
            ComponentMask(std::vector<bool>{true, false, false}));
          c->close();
        }
      if (prm.linear_solver == LinearSolverType::block)
        {
          velocity_block_constraints.clear();
          velocity_block_constraints.reinit(relevant);
          for (const auto &line : homogeneous.get_lines())
            {
              velocity_block_constraints.add_line(line.index);
              if (std::none_of(line.entries.begin(),
                               line.entries.end(),
                               [&](const auto &entry) {
                                 return entry.first >= extra_offset();
                               }))
                velocity_block_constraints.add_entries(line.index,
                                                       line.entries);
            }
          velocity_block_constraints.close();
        }
    }
  } // namespace flow
} // namespace mbshell
