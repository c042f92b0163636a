#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe_values.h>

#include <mbshell/flow/boundary_faces.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/interface_postprocessing.h>

#include "cell_local_indices.h"

#include <cmath>
#include <set>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using TrilinosWrappers::MPI::Vector;

    InterfaceIntegrals
    interface_integrals(const AxisymmetricNavierStokes &ns,
                        const FlowStepData             &data,
                        const Vector                   &solution)
    {
      const auto &dofs  = ns.dof_handler();
      const auto &fe    = dofs.get_fe();
      const auto &owned = ns.owned_dofs();
      // The total force is the weak residual tested with the lifting of e_z
      // on the interface (consistent with the discrete equations).
      const Vector r = ns.weak_residual(data, solution);

      const QGauss<1>                      face_quadrature(3);
      FEFaceValues<2>                      face_fev(ns.mesh_motion().mapping(),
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
      result.F_P = two_pi * Utilities::MPI::sum(F_P, ns.communicator());
      result.Q   = two_pi * Utilities::MPI::sum(Q, ns.communicator());
      result.F_V =
        two_pi * Utilities::MPI::sum(total, ns.communicator()) - result.F_P;
      return result;
    }

    std::vector<std::array<double, 4>>
    interface_tractions(const AxisymmetricNavierStokes &ns,
                        const FlowStepData             &data,
                        const Vector                   &solution)
    {
      const auto &dofs  = ns.dof_handler();
      const auto &fe    = dofs.get_fe();
      const auto &owned = ns.owned_dofs();
      const auto  comm  = ns.communicator();
      Vector      r     = ns.weak_residual(data, solution); // -R
      // The uniform pressure_gauge on the bubble adds gauge * n_fluid:
      // its consistent nodal load is int x phi.n_fluid.
      Vector          lumped(owned, comm), gauge_load(owned, comm);
      const QGauss<1> face_quadrature(3);
      FEFaceValues<2> face_fev(ns.mesh_motion().mapping(),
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
      Vector r_ghosted = ns.new_vector(), m_ghosted = ns.new_vector();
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
              const auto ix = indices[i];
              const auto iz = indices[fe.component_to_system_index(1, base)];
              const Point<2> X =
                ns.mesh_motion().mapping().transform_unit_to_real_cell(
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

    LiquidEnergy
    liquid_energy(const AxisymmetricNavierStokes &ns, const Vector &solution)
    {
      const auto                        &dofs = ns.dof_handler();
      const auto                        &fe   = dofs.get_fe();
      const double                       Re   = ns.parameters().Re;
      const QGauss<2>                    quadrature(fe.degree + 1);
      const QGauss<1>                    face_quadrature(fe.degree + 1);
      FEValues<2>                        fev(ns.mesh_motion().mapping(),
                      fe,
                      quadrature,
                      update_values | update_gradients |
                        update_quadrature_points | update_JxW_values);
      FEFaceValues<2>                    face_fev(ns.mesh_motion().mapping(),
                               fe,
                               face_quadrature,
                               update_values | update_normal_vectors |
                                 update_quadrature_points | update_JxW_values);
      const FEValuesExtractors::Vector   velocity(0);
      std::vector<Tensor<1, 2>>          u_q(quadrature.size());
      std::vector<SymmetricTensor<2, 2>> D_q(quadrature.size());
      std::vector<Tensor<1, 2>>          uf_q(face_quadrature.size());
      LiquidEnergy                       e;
      const CellLocalIndices *local = ns.cell_local_indices(solution);
      std::vector<types::global_dof_index> indices(fe.dofs_per_cell);
      std::vector<double>                  values(fe.dofs_per_cell);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fev.reinit(cell);
            cell->get_dof_indices(indices);
            CellLocalIndices::read(local,
                                   solution,
                                   cell->active_cell_index(),
                                   indices,
                                   values.data());
            fev[velocity].get_function_values_from_local_dof_values(values,
                                                                    u_q);
            fev[velocity]
              .get_function_symmetric_gradients_from_local_dof_values(values,
                                                                      D_q);
            for (const unsigned int q : fev.quadrature_point_indices())
              {
                const double x = fev.quadrature_point(q)[0];
                e.kinetic += 0.5 * (u_q[q] * u_q[q]) * x * fev.JxW(q);
                // With the hoop strain rate u_x/x: (u_x/x)^2 times the x
                // of the volume element (Gauss points lie off the axis).
                e.dissipation_rate +=
                  2. / Re * (D_q[q] * D_q[q] * x + u_q[q][0] * u_q[q][0] / x) *
                  fev.JxW(q);
              }
          }
      for_each_boundary_face(
        dofs, boundary::interface, [&](const auto &cell, const unsigned int f) {
          face_fev.reinit(cell, f);
          face_fev[velocity].get_function_values(solution, uf_q);
          for (const unsigned int q : face_fev.quadrature_point_indices())
            e.Q -= face_fev.quadrature_point(q)[0] *
                   (uf_q[q] * face_fev.normal_vector(q)) * face_fev.JxW(q);
        });
      const double two_pi = 2. * numbers::PI;
      const auto   comm   = ns.communicator();
      e.kinetic           = two_pi * Utilities::MPI::sum(e.kinetic, comm);
      e.dissipation_rate =
        two_pi * Utilities::MPI::sum(e.dissipation_rate, comm);
      e.Q = two_pi * Utilities::MPI::sum(e.Q, comm);
      return e;
    }

    FlowErrors
    flow_errors(const AxisymmetricNavierStokes &ns,
                const Vector                   &solution,
                const Function<2>              &exact)
    {
      const auto                      &dofs = ns.dof_handler();
      const auto                      &fe   = dofs.get_fe();
      const auto                       comm = ns.communicator();
      const QGauss<2>                  quadrature(4);
      const QGauss<1>                  face_quadrature(4);
      FEValues<2>                      fev(ns.mesh_motion().mapping(),
                      fe,
                      quadrature,
                      update_values | update_quadrature_points |
                        update_JxW_values);
      FEFaceValues<2>                  face_fev(ns.mesh_motion().mapping(),
                               fe,
                               face_quadrature,
                               update_values | update_quadrature_points);
      const FEValuesExtractors::Vector velocity(0);
      const FEValuesExtractors::Scalar pressure(2);
      std::vector<Tensor<1, 2>>        u_q(quadrature.size());
      std::vector<double> p_q(quadrature.size()), pf_q(face_quadrature.size());
      dealii::Vector<double> e(3);
      FlowErrors             r;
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
    mean_interface_pressure(const AxisymmetricNavierStokes &ns,
                            const Vector                   &solution)
    {
      const auto                      &dofs = ns.dof_handler();
      const auto                      &fe   = dofs.get_fe();
      const QGauss<1>                  face_quadrature(3);
      FEFaceValues<2>                  face_fev(ns.mesh_motion().mapping(),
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
      return Utilities::MPI::sum(integral, ns.communicator()) /
             Utilities::MPI::sum(area, ns.communicator());
    }
  } // namespace flow
} // namespace mbshell
