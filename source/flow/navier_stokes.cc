#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/timing.h>
#include <mbshell/flow/block_preconditioner.h>
#include <mbshell/flow/boundary_faces.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/navier_stokes.h>
#include <mbshell/flow/vector_helpers.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using TrilinosWrappers::MPI::Vector;

    void
    FlowParameters::declare_parameters(ParameterHandler &prm)
    {
      const FlowParameters d;
      prm.enter_subsection("Flow");
      prm.declare_entry(
        "Far-field condition",
        d.far_field,
        Patterns::Selection("traction|potential correction"),
        "Traction -P_inf n on the outer sphere, or with the "
        "potential-flow correction P_inf + dQ/dt/(4 pi R_inf).");
      prm.declare_entry(
        "Linear solver",
        d.linear_solver,
        Patterns::Selection("direct|gmres|block"),
        "direct: factorise every Newton iteration; gmres: "
        "GMRES preconditioned by a lagged factorisation, "
        "refactorised when GMRES needs too many iterations; "
        "block: GMRES with the block-triangular preconditioner "
        "(AMG velocity block, Cahouet-Chabard Schur complement).");
      prm.declare_entry("Direct solver",
                        d.direct_solver,
                        Patterns::Selection("Amesos_Klu|Amesos_Mumps"),
                        "Trilinos Amesos package for the factorisation.");
      prm.declare_entry("Newton tolerance",
                        Patterns::Tools::to_string(d.newton_tolerance),
                        Patterns::Double(1e-15, 1e-3),
                        "Max-norm of the Newton update, relative.");
      prm.declare_entry(
        "Maximum Newton iterations",
        Patterns::Tools::to_string(d.max_newton),
        Patterns::Integer(1, 100),
        "A step is rejected (and retried smaller) beyond this.");
      prm.declare_entry("Maximum GMRES iterations",
                        Patterns::Tools::to_string(d.max_gmres),
                        Patterns::Integer(1, 1000),
                        "With the gmres solver: refactorise beyond this.");
      prm.leave_subsection();
    }

    void
    FlowParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Flow");
      far_field        = prm.get("Far-field condition");
      linear_solver    = prm.get("Linear solver");
      direct_solver    = prm.get("Direct solver");
      newton_tolerance = prm.get_double("Newton tolerance");
      max_newton       = prm.get_integer("Maximum Newton iterations");
      max_gmres        = prm.get_integer("Maximum GMRES iterations");
      prm.leave_subsection();
    }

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
      DoFTools::extract_locally_relevant_dofs(dofs, relevant_fluid);
      owned    = IndexSet(n_fluid + n_extra);
      relevant = IndexSet(n_fluid + n_extra);
      owned.add_indices(dofs.locally_owned_dofs());
      relevant.add_indices(relevant_fluid);
      if (coupling)
        {
          if (prm.linear_solver == "block")
            throw BadParameter("Flow/Linear solver",
                               prm.linear_solver,
                               "direct or gmres for the coupled bubble (the "
                               "block preconditioner has no shell block)");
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
      jacobian.reinit(owned, owned, dsp, comm);
      if (prm.linear_solver == "block")
        {
          const std::vector<types::global_dof_index> per_component =
            DoFTools::count_dofs_per_fe_component(dofs);
          n_velocity                = per_component[0] + per_component[1];
          const IndexSet owned_u    = owned.get_view(0, n_velocity);
          const IndexSet relevant_u = relevant.get_view(0, n_velocity);
          const IndexSet owned_p    = owned.get_view(n_velocity, dofs.n_dofs());
          const IndexSet relevant_p =
            relevant.get_view(n_velocity, dofs.n_dofs());
          DynamicSparsityPattern dsp_u(relevant_u), dsp_p(relevant_p);
          std::vector<types::global_dof_index> indices(fe.dofs_per_cell),
            u_indices, p_indices;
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
                homogeneous.add_entries_local_to_global(u_indices,
                                                        dsp_u,
                                                        false);
                for (auto &i : p_indices)
                  i -= n_velocity;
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
          velocity_block.reinit(owned_u, owned_u, dsp_u, comm);
          pressure_mass.reinit(owned_p, owned_p, dsp_p, comm);
          pressure_laplace.reinit(owned_p, owned_p, dsp_p, comm);
          // Cahouet-Chabard: the pressure Laplacian carries Dirichlet
          // conditions where the momentum equation has a traction one.
          pressure_laplace_constraints.reinit(relevant_p);
          for (const auto i : far_field_pressure_dofs)
            if (relevant.is_element(i))
              pressure_laplace_constraints.add_line(i - n_velocity);
          pressure_laplace_constraints.close();
          // Near null space of the velocity block: one constant per
          // component, over the locally owned velocity rows in order.
          velocity_modes.assign(2, std::vector<bool>(owned_u.n_elements()));
          for (unsigned int c = 0; c < 2; ++c)
            {
              std::vector<bool> mask(3, false);
              mask[c] = true;
              const IndexSet component =
                DoFTools::extract_dofs(dofs, ComponentMask(mask));
              unsigned int k = 0;
              for (const auto i : owned_u)
                velocity_modes[c][k++] = component.is_element(i);
            }
        }
    }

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

    Vector
    AxisymmetricNavierStokes::fluid_part(const Vector &v) const
    {
      Vector owned_fluid(dofs.locally_owned_dofs(), comm);
      for (const auto i : owned_fluid.locally_owned_elements())
        owned_fluid[i] = v[i];
      owned_fluid.compress(VectorOperation::insert);
      Vector ghosted(dofs.locally_owned_dofs(), relevant_fluid, comm);
      ghosted = owned_fluid;
      return ghosted;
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
    AxisymmetricNavierStokes::add_far_field_volume_jacobian(
      const dealii::Vector<double>               &load,
      const std::vector<types::global_dof_index> &indices,
      const double                                weight,
      const dealii::Vector<double>               &volume_gradient)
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
    AxisymmetricNavierStokes::add_extra_terms(const FlowStepData &data,
                                              const Vector       &u,
                                              const bool          with_jacobian,
                                              Vector             &rhs)
    {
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
          jacobian.add(n0 + i, m, columns.data(), values.data());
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
    }

    void
    AxisymmetricNavierStokes::add_block_matrices(
      const FEValues<2>                          &fev,
      const FullMatrix<double>                   &A,
      const std::vector<types::global_dof_index> &indices)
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
            p_global.push_back(indices[i] - n_velocity);
          }
      FullMatrix<double> A_uu(u_local.size(), u_local.size());
      for (unsigned int i = 0; i < u_local.size(); ++i)
        for (unsigned int j = 0; j < u_local.size(); ++j)
          A_uu(i, j) = A(u_local[i], u_local[j]);
      homogeneous.distribute_local_to_global(A_uu, u_global, velocity_block);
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
      pressure_mass.add(p_global, M);
      pressure_laplace_constraints.distribute_local_to_global(K,
                                                              p_global,
                                                              pressure_laplace);
    }

    void
    AxisymmetricNavierStokes::assemble(const FlowStepData &data,
                                       const Vector       &u,
                                       const bool          with_jacobian,
                                       const AffineConstraints<double> &c,
                                       Vector                          &rhs)
    {
      const QGauss<2>   quadrature(3);
      const QGauss<1>   face_quadrature(3);
      const Mapping<2> &mapping = mesh.mapping();
      const auto       &mesh_fe = mesh.dof_handler().get_fe();
      FEValues<2>       fev(mapping,
                      fe,
                      quadrature,
                      update_values | update_gradients |
                        update_quadrature_points | update_JxW_values);
      FEValues<2>       mesh_fev(mapping, mesh_fe, quadrature, update_values);
      FEFaceValues<2>   face_fev(mapping,
                               fe,
                               face_quadrature,
                               update_values | update_normal_vectors |
                                 update_quadrature_points | update_JxW_values);
      const FEValuesExtractors::Vector velocity(0), mesh_velocity(0);
      const FEValuesExtractors::Scalar pressure(2);
      const unsigned int     n = fe.dofs_per_cell, nq = quadrature.size();
      FullMatrix<double>     A(n, n);
      dealii::Vector<double> b(n);
      std::vector<types::global_dof_index> indices(n);
      std::vector<Tensor<1, 2>>            u_q(nq), w_q(nq), u_t(nq), old_q(nq);
      std::vector<Tensor<2, 2>>            grad_u(nq);
      std::vector<double>                  p_q(nq);
      std::vector<Tensor<1, 2>>            phi(n);
      std::vector<Tensor<2, 2>>            grad_phi(n);
      std::vector<SymmetricTensor<2, 2>>   D_phi(n);
      std::vector<double>                  div_phi(n), psi(n);
      const double                         nu2 = 2. / prm.Re;
      const double a0 = data.bdf.empty() ? 0. : data.bdf[0];
      // The far-field pressure, with the coupled volume term if any.
      dealii::Vector<double> far_field_load(n), volume_gradient;
      double P_far = data.far_field_pressure - data.pressure_gauge;
      if (coupling && data.far_field_volume_weight != 0.)
        P_far += data.far_field_volume_weight *
                 coupling->volume(extra_values(u), &volume_gradient);

      if (with_jacobian)
        jacobian = 0.;
      if (with_jacobian && n_velocity > 0)
        for (auto *m : {&velocity_block, &pressure_mass, &pressure_laplace})
          *m = 0.;
      rhs = 0.;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fev.reinit(cell);
            const typename DoFHandler<2>::active_cell_iterator mesh_cell(
              &tria, cell->level(), cell->index(), &mesh.dof_handler());
            mesh_fev.reinit(mesh_cell);
            fev[velocity].get_function_values(u, u_q);
            fev[velocity].get_function_gradients(u, grad_u);
            fev[pressure].get_function_values(u, p_q);
            for (unsigned int q = 0; q < nq; ++q)
              {
                u_t[q] = a0 * u_q[q];
                w_q[q] = Tensor<1, 2>();
              }
            for (unsigned int k = 0; k < data.old.size(); ++k)
              {
                fev[velocity].get_function_values(*data.old[k], old_q);
                for (unsigned int q = 0; q < nq; ++q)
                  u_t[q] += data.bdf[k + 1] * old_q[q];
              }
            if (data.mesh_velocity)
              mesh_fev[mesh_velocity].get_function_values(*data.mesh_velocity,
                                                          w_q);

            A = 0.;
            b = 0.;
            for (unsigned int q = 0; q < nq; ++q)
              {
                const double                x     = fev.quadrature_point(q)[0];
                const double                dx    = fev.JxW(q);
                const Tensor<1, 2>          conv  = u_q[q] - w_q[q];
                const SymmetricTensor<2, 2> D_u   = symmetrize(grad_u[q]);
                const double                div_u = trace(grad_u[q]);
                const Tensor<1, 2>          accel = u_t[q] + grad_u[q] * conv;
                for (unsigned int i = 0; i < n; ++i)
                  {
                    phi[i]      = fev[velocity].value(i, q);
                    grad_phi[i] = fev[velocity].gradient(i, q);
                    D_phi[i]    = symmetrize(grad_phi[i]);
                    div_phi[i]  = trace(grad_phi[i]);
                    psi[i]      = fev[pressure].value(i, q);
                  }
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const double R =
                      x * (phi[i] * accel + nu2 * (D_u * D_phi[i]) -
                           p_q[q] * div_phi[i]) +
                      nu2 * u_q[q][0] * phi[i][0] / x - p_q[q] * phi[i][0] -
                      psi[i] * (x * div_u + u_q[q][0]);
                    b(i) -= R * dx;
                    if (!with_jacobian)
                      continue;
                    for (unsigned int j = 0; j < n; ++j)
                      {
                        const double J =
                          x * (phi[i] * (a0 * phi[j] + grad_phi[j] * conv +
                                         grad_u[q] * phi[j]) +
                               nu2 * (D_phi[j] * D_phi[i]) -
                               psi[j] * div_phi[i]) +
                          nu2 * phi[j][0] * phi[i][0] / x - psi[j] * phi[i][0] -
                          psi[i] * (x * div_phi[j] + phi[j][0]);
                        A(i, j) += J * dx;
                      }
                  }
              }
            cell->get_dof_indices(indices);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == boundary::far_field &&
                  (!data.far_field_velocity || data.far_field_inflow_only))
                {
                  // load_i = int x phi_i.n, tested by the far-field pressure
                  face_fev.reinit(cell, f);
                  far_field_load = 0.;
                  for (const unsigned int q :
                       face_fev.quadrature_point_indices())
                    {
                      const double x = face_fev.quadrature_point(q)[0];
                      for (unsigned int i = 0; i < n; ++i)
                        far_field_load(i) += x *
                                             (face_fev[velocity].value(i, q) *
                                              face_fev.normal_vector(q)) *
                                             face_fev.JxW(q);
                    }
                  b.add(-P_far, far_field_load);
                  if (with_jacobian && data.far_field_volume_weight != 0. &&
                      &c == &homogeneous)
                    add_far_field_volume_jacobian(far_field_load,
                                                  indices,
                                                  data.far_field_volume_weight,
                                                  volume_gradient);
                }
            if (with_jacobian && n_velocity > 0)
              add_block_matrices(fev, A, indices);
            if (with_jacobian)
              c.distribute_local_to_global(A, b, indices, jacobian, rhs);
            else
              c.distribute_local_to_global(b, indices, rhs);
          }
      // The coupling's own equations belong to the condensed system only.
      if (coupling && &c == &homogeneous)
        add_extra_terms(data, u, with_jacobian, rhs);
      if (with_jacobian)
        jacobian.compress(VectorOperation::add);
      if (with_jacobian && n_velocity > 0)
        for (auto *m : {&velocity_block, &pressure_mass, &pressure_laplace})
          m->compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);
    }

    namespace
    {
      /// A lagged factorisation used as a preconditioner.
      struct FactorisationPreconditioner
      {
        TrilinosWrappers::SolverDirect *solver;
        void
        vmult(Vector &dst, const Vector &src) const
        {
          solver->solve(dst, src);
        }
      };
    } // namespace

    unsigned int
    AxisymmetricNavierStokes::linear_solve(Vector       &du,
                                           const Vector &rhs,
                                           const double  current_a0)
    {
      auto refactorise = [&]() {
        factorisation = std::make_unique<TrilinosWrappers::SolverDirect>(
          direct_control,
          TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                         prm.direct_solver));
        factorisation->initialize(jacobian);
        factorised_a0 = current_a0;
      };
      if (prm.linear_solver == "block")
        {
          const BlockSchurPreconditioner preconditioner(jacobian,
                                                        velocity_block,
                                                        pressure_mass,
                                                        pressure_laplace,
                                                        n_velocity,
                                                        2. / prm.Re,
                                                        current_a0,
                                                        velocity_modes);
          // Inexact Newton: 1e-8 relative is enough for the Newton update
          // tolerance.
          SolverControl control(std::max(prm.max_gmres, 300u),
                                1e-8 * rhs.l2_norm());
          SolverGMRES<Vector>::AdditionalData gmres_data(100);
          SolverGMRES<Vector>                 gmres(control, gmres_data);
          du = 0.;
          try
            {
              gmres.solve(jacobian, du, rhs, preconditioner);
              return control.last_step();
            }
          catch (const SolverControl::NoConvergence &)
            {
              // The preconditioner is not robust yet (doc/flow.md): fall
              // back to a factorisation rather than fail the step.
              refactorise();
              factorisation->solve(du, rhs);
              return control.last_step() + 1;
            }
        }
      if (prm.linear_solver == "direct" || !factorisation)
        {
          refactorise();
          factorisation->solve(du, rhs);
          return 1;
        }
      SolverControl       control(prm.max_gmres, 1e-10 * rhs.l2_norm());
      SolverGMRES<Vector> gmres(control);
      try
        {
          du = 0.;
          gmres.solve(jacobian,
                      du,
                      rhs,
                      FactorisationPreconditioner{factorisation.get()});
          return control.last_step();
        }
      catch (const SolverControl::NoConvergence &)
        {
          refactorise();
          factorisation->solve(du, rhs);
          return control.last_step() + 1;
        }
    }

    NewtonReport
    AxisymmetricNavierStokes::solve(
      const FlowStepData                        &data,
      Vector                                    &solution,
      const std::function<void(const Vector &)> &update_geometry)
    {
      make_constraints(data);
      const double a0 = data.bdf.empty() ? 0. : data.bdf[0];
      if (factorisation && std::abs(a0 - factorised_a0) > 0.25 * std::abs(a0))
        factorisation.reset();
      Vector u(owned, comm), du(owned, comm), rhs(owned, comm);
      add_owned(1., solution, u);
      boundary_values.distribute(u);
      solution = u;
      NewtonReport report;
      for (unsigned int it = 0; it < prm.max_newton; ++it)
        {
          if (update_geometry)
            update_geometry(solution);
          {
            const auto scope = timed_section(timer, "flow assembly");
            assemble(data, solution, true, homogeneous, rhs);
          }
          report.residual = rhs.linfty_norm();
          if (!std::isfinite(report.residual))
            return report;
          {
            const auto scope = timed_section(timer, "flow linear solve");
            report.linear_iterations += linear_solve(du, rhs, a0);
          }
          homogeneous.distribute(du);
          u += du;
          solution          = u;
          report.iterations = it + 1;
          if (du.linfty_norm() <
              prm.newton_tolerance * std::max(1., u.linfty_norm()))
            {
              report.converged = true;
              return report;
            }
        }
      return report;
    }

    Vector
    AxisymmetricNavierStokes::weak_residual(const FlowStepData &data,
                                            const Vector       &solution) const
    {
      // The residual without constraints keeps the interface rows (the
      // reactions); assemble() is logically const here (no Jacobian).
      auto &self = const_cast<AxisymmetricNavierStokes &>(*this);
      AffineConstraints<double> none;
      none.close();
      Vector r(owned, comm);
      self.assemble(data, solution, false, none, r);
      return r;
    }

    InterfaceIntegrals
    AxisymmetricNavierStokes::interface_integrals(const FlowStepData &data,
                                                  const Vector &solution) const
    {
      // The total force is the weak residual tested with the lifting of e_z
      // on the interface (consistent with the discrete equations).
      const Vector r = weak_residual(data, solution);

      const QGauss<1>                      face_quadrature(3);
      FEFaceValues<2>                      face_fev(mesh.mapping(),
                               fe,
                               face_quadrature,
                               update_values | update_normal_vectors |
                                 update_quadrature_points | update_JxW_values);
      const FEValuesExtractors::Vector     velocity(0);
      const FEValuesExtractors::Scalar     pressure(2);
      std::vector<Tensor<1, 2>>            u_q(face_quadrature.size());
      std::vector<double>                  p_q(face_quadrature.size());
      std::vector<types::global_dof_index> indices(fe.dofs_per_cell);
      IndexSet                             z_dofs(dofs.n_dofs());
      double                               total = 0., F_P = 0., Q = 0.;
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
            if (fe.system_to_component_index(i).first == 1 &&
                fe.has_support_on_face(i, f) && owned.is_element(indices[i]))
              z_dofs.add_index(indices[i]);
          face_fev.reinit(cell, f);
          face_fev[velocity].get_function_values(solution, u_q);
          face_fev[pressure].get_function_values(solution, p_q);
          for (const unsigned int q : face_fev.quadrature_point_indices())
            {
              // The bubble's outward normal is minus the domain's.
              const Tensor<1, 2> n_b = -face_fev.normal_vector(q);
              const double       x   = face_fev.quadrature_point(q)[0];
              F_P -= x * p_q[q] * n_b[1] * face_fev.JxW(q);
              Q += x * (u_q[q] * n_b) * face_fev.JxW(q);
            }
        });
      for (const auto i : z_dofs)
        total += r[i]; // r = -R
      const double       two_pi = 2. * numbers::PI;
      InterfaceIntegrals result;
      result.F_P = two_pi * Utilities::MPI::sum(F_P, comm);
      result.Q   = two_pi * Utilities::MPI::sum(Q, comm);
      result.F_V = two_pi * Utilities::MPI::sum(total, comm) - result.F_P;
      return result;
    }

    std::vector<std::array<double, 4>>
    AxisymmetricNavierStokes::interface_tractions(const FlowStepData &data,
                                                  const Vector &solution) const
    {
      Vector r = weak_residual(data, solution); // -R
      // The uniform pressure_gauge on the bubble adds gauge * n_fluid:
      // its consistent nodal load is int x phi.n_fluid.
      Vector          lumped(owned, comm), gauge_load(owned, comm);
      const QGauss<1> face_quadrature(3);
      FEFaceValues<2> face_fev(mesh.mapping(),
                               fe,
                               face_quadrature,
                               update_values | update_quadrature_points |
                                 update_JxW_values | update_normal_vectors);
      std::vector<types::global_dof_index> indices(fe.dofs_per_cell);
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          cell->get_dof_indices(indices);
          face_fev.reinit(cell, f);
          for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
            if (const unsigned int c = fe.system_to_component_index(i).first;
                c < 2)
              for (const unsigned int q : face_fev.quadrature_point_indices())
                {
                  const double x_phi_JxW =
                    face_fev.quadrature_point(q)[0] *
                    face_fev.shape_value_component(i, q, c) * face_fev.JxW(q);
                  lumped(indices[i]) += x_phi_JxW;
                  gauge_load(indices[i]) +=
                    x_phi_JxW * face_fev.normal_vector(q)[c];
                }
        });
      lumped.compress(VectorOperation::add);
      gauge_load.compress(VectorOperation::add);
      r.add(data.pressure_gauge, gauge_load);
      Vector r_ghosted(owned, relevant, comm), m_ghosted(owned, relevant, comm);
      r_ghosted = r;
      m_ghosted = lumped;
      std::vector<std::array<double, 4>> result;
      std::set<types::global_dof_index>  done;
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
            {
              const auto [component, base] = fe.system_to_component_index(i);
              if (component != 0 || !fe.has_support_on_face(i, f) ||
                  !done.insert(indices[i]).second)
                continue;
              const auto ix    = indices[i];
              const auto iz    = indices[fe.component_to_system_index(1, base)];
              const Point<2> X = mesh.mapping().transform_unit_to_real_cell(
                cell, fe.unit_support_point(i));
              // At the poles the x row is constrained away (u_x = 0 on the
              // axis) and its lumped length vanishes: t_x = 0 there.
              const double tx =
                m_ghosted[ix] > 0. ? r_ghosted[ix] / m_ghosted[ix] : 0.;
              result.push_back(
                {{X[0], X[1], tx, r_ghosted[iz] / m_ghosted[iz]}});
            }
        });
      return result;
    }

    AxisymmetricNavierStokes::Errors
    AxisymmetricNavierStokes::errors(const Vector      &solution,
                                     const Function<2> &exact) const
    {
      const QGauss<2>                  quadrature(4);
      const QGauss<1>                  face_quadrature(4);
      FEValues<2>                      fev(mesh.mapping(),
                      fe,
                      quadrature,
                      update_values | update_quadrature_points |
                        update_JxW_values);
      FEFaceValues<2>                  face_fev(mesh.mapping(),
                               fe,
                               face_quadrature,
                               update_values | update_quadrature_points);
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(2);
      std::vector<Tensor<1, 2>>        u_q(quadrature.size());
      std::vector<double> p_q(quadrature.size()), pf_q(face_quadrature.size());
      dealii::Vector<double> e(3);
      Errors                 r;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fev.reinit(cell);
            fev[velocity].get_function_values(solution, u_q);
            fev[pressure].get_function_values(solution, p_q);
            for (const unsigned int q : fev.quadrature_point_indices())
              {
                const Point<2> &X = fev.quadrature_point(q);
                exact.vector_value(X, e);
                const double w = X[0] * fev.JxW(q);
                r.velocity_L2 += w * (std::pow(u_q[q][0] - e[0], 2) +
                                      std::pow(u_q[q][1] - e[1], 2));
                r.pressure_L2 += w * std::pow(p_q[q] - e[2], 2);
              }
          }
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          face_fev.reinit(cell, f);
          face_fev[pressure].get_function_values(solution, pf_q);
          for (const unsigned int q : face_fev.quadrature_point_indices())
            r.interface_pressure_max =
              std::max(r.interface_pressure_max,
                       std::abs(pf_q[q] -
                                exact.value(face_fev.quadrature_point(q), 2)));
        });
      r.velocity_L2 = std::sqrt(Utilities::MPI::sum(r.velocity_L2, comm));
      r.pressure_L2 = std::sqrt(Utilities::MPI::sum(r.pressure_L2, comm));
      r.interface_pressure_max =
        Utilities::MPI::max(r.interface_pressure_max, comm);
      return r;
    }

    double
    AxisymmetricNavierStokes::mean_interface_pressure(
      const Vector &solution) const
    {
      const QGauss<1>                  face_quadrature(3);
      FEFaceValues<2>                  face_fev(mesh.mapping(),
                               fe,
                               face_quadrature,
                               update_values | update_quadrature_points |
                                 update_JxW_values);
      const FEValuesExtractors::Scalar pressure(2);
      std::vector<double>              p_q(face_quadrature.size());
      double                           integral = 0., area = 0.;
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          face_fev.reinit(cell, f);
          face_fev[pressure].get_function_values(solution, p_q);
          for (const unsigned int q : face_fev.quadrature_point_indices())
            {
              const double w =
                face_fev.quadrature_point(q)[0] * face_fev.JxW(q);
              integral += w * p_q[q];
              area += w;
            }
        });
      return Utilities::MPI::sum(integral, comm) /
             Utilities::MPI::sum(area, comm);
    }
  } // namespace flow
} // namespace mbshell
