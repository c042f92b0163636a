// Stability of the multiplier: the liquid's traction on the bubble at the
// interface nodes (the reaction of the no-slip constraint per unit area)
// for the Case I sphere driven at 1 MHz, eps = 0.5, after a tenth of a
// period (fixed steps T/100), on three meshes (shell elements and interface
// faces doubled, first cell halved). The massless shell balances it, so its
// normal component must be the uniform
//   t_n = -P_G + 2 (tau + tau_v + 1/We) / R
// of the reduced model's laws at the bubble's R and dR/dt, and its tangential
// component zero. Checked: the max deviation from that converges under
// refinement, and the node-to-node oscillation (the deviation of each node
// from the mean of its neighbours) does too, and is below 1 % of the
// traction's dynamic part (t_n + P_st) on the finest mesh. The nodal
// traction is the reaction over the row-sum lumped x-weighted trace length,
// which for the Q2 trace leaves a vertex/mid-side alternation of the order
// of the lumping error; the two pole nodes (on the axis) are left out.
// The same on a bubble with a broad dent at the north pole (Gaussian, depth
// 0.1 R0, width 0.5 rad, resolved by every mesh), whose traction varies
// along the interface: in the frame of the surface (normal from the
// neighbouring nodes), the traction at the material points shared by the
// three meshes converges to the finest mesh's, the node-to-node oscillation
// of both components shrinks at least like h^0.8 (a spurious mode would
// not), and the normal component's is below 1 % of the dynamic part on the
// finest mesh. (The tangential component's vertex/mid-side alternation
// falls only at first order: doc/coupling.md.)

#include <deal.II/base/convergence_table.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "../tests.h"

#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  using Nodes = std::vector<std::array<double, 4>>; // x, z, t_x, t_z

  /// Level 0, 1, 2: shell elements and interface faces doubled, first cell
  /// halved.
  Resolution
  level_resolution(const unsigned int level)
  {
    Resolution r;
    r.shell_elements  = 8u << level;
    r.interface_faces = 16u << level;
    r.first_cell      = 0.05 / (1u << level);
    return r;
  }

  /// The nodal tractions after the last step, along the interface from the
  /// north pole to the south pole (poles included).
  Nodes
  sorted_interface_tractions(const SphereRun &run)
  {
    const auto &solver = run.bubble->integrator();
    Nodes       nodes  = flow::interface_tractions(solver.navier_stokes(),
                                            solver.last_step_data(),
                                            solver.solution());
    std::sort(nodes.begin(), nodes.end(), [](const auto &a, const auto &b) {
      return std::atan2(a[0], a[1]) < std::atan2(b[0], b[1]);
    });
    return nodes;
  }

  /// max over the inner entries of |v_i - (v_(i-1) + v_(i+1))/2|.
  double
  node_to_node_oscillation(const std::vector<double> &v)
  {
    double osc = 0.;
    for (unsigned int i = 1; i + 1 < v.size(); ++i)
      osc = std::max(osc, std::abs(v[i] - 0.5 * (v[i - 1] + v[i + 1])));
    return osc;
  }

  void
  write_with_rates(dealii::ConvergenceTable       &table,
                   const std::vector<std::string> &columns,
                   std::ostream                   &out)
  {
    for (const auto &c : columns)
      {
        table.set_scientific(c, true);
        table.set_precision(c, 6);
        table.evaluate_convergence_rates(
          c,
          "interface faces",
          dealii::ConvergenceTable::reduction_rate_log2,
          1);
      }
    table.write_text(std::cout);
    table.write_text(out);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Tractions to 1e-5 relative (their deviations from the shell balance
  // are 1e-3 and their oscillations 1e-4 of the traction).
  std::ofstream            out = golden_output(1e-5, 1e-12);
  const PhysicalParameters physical;
  Forcing                  forcing;
  forcing.amplitude = 0.5;
  forcing.periods   = 0.1;
  dealii::ConvergenceTable table;
  std::vector<double>      deviation, oscillation;
  double                   dynamic = 0.;
  for (unsigned int level = 0; level < 3; ++level)
    {
      SphereRun run(physical,
                    forcing,
                    level_resolution(level),
                    fixed_steps(2. * M_PI / 100.),
                    MPI_COMM_WORLD);
      double    R_old = 1., R = 1., dt = 0.;
      run.bubble->integrator().run(forcing.end_time(),
                                   [&](const time::StepReport &s) {
                                     R_old = R;
                                     R     = run.bubble->equivalent_radius();
                                     dt    = s.dt;
                                   });
      Nodes        nodes = sorted_interface_tractions(run);
      const double P_G =
        run.bubble->coupling().gas_pressure(run.bubble->shape());
      const auto   bubble = run.reduced_model();
      const double t_n_expected =
        -P_G + 2. *
                 (bubble.membrane_tension(R, (R - R_old) / dt) +
                  run.scene.material.inv_We) /
                 R;
      dynamic = std::abs(t_n_expected + run.scales.P_st);
      // The pole nodes sit on the axis, where the x row is the reaction of
      // the symmetry condition u_x = 0, not a traction: left out.
      nodes.erase(nodes.begin());
      nodes.pop_back();
      std::vector<double> t_n(nodes.size());
      double              dev = 0.;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        {
          const double norm = std::hypot(nodes[i][0], nodes[i][1]);
          const double nx = nodes[i][0] / norm, nz = nodes[i][1] / norm;
          t_n[i]           = nodes[i][2] * nx + nodes[i][3] * nz;
          const double t_t = -nodes[i][2] * nz + nodes[i][3] * nx;
          dev = std::max({dev, std::abs(t_n[i] - t_n_expected), std::abs(t_t)});
        }
      deviation.push_back(dev);
      oscillation.push_back(node_to_node_oscillation(t_n));
      table.add_value("interface faces", 16u << level);
      table.add_value("max traction deviation", dev);
      table.add_value("max node-to-node oscillation", oscillation.back());
    }
  write_with_rates(table,
                   {"max traction deviation", "max node-to-node oscillation"},
                   out);
  out << "dynamic part of the traction |t_n + P_st| = " << dynamic << std::endl;
  std::cout << "dynamic part of the traction |t_n + P_st| = " << dynamic
            << std::endl;
  const bool converges =
    deviation[2] < deviation[1] && deviation[1] < deviation[0];
  const bool smooth =
    oscillation[2] < oscillation[1] && oscillation[2] < 1e-2 * dynamic;
  out
    << "traction deviation from the shell balance decreases under refinement: "
    << converges << std::endl
    << "node-to-node oscillation decreases and is below 1 % of the dynamic "
       "traction: "
    << smooth << std::endl;

  // The dented bubble against its finest mesh, at the shared nodes.
  shell::ReferenceShapeParameters dent;
  dent.location   = shell::ReferenceShapeParameters::Location::north;
  dent.profile    = shell::ReferenceShapeParameters::Profile::gaussian;
  dent.width_from = shell::ReferenceShapeParameters::WidthFrom::theta0;
  dent.theta0     = 0.5;
  std::vector<std::vector<std::array<double, 2>>> levels; // t_n, t_t
  for (unsigned int level = 0; level < 3; ++level)
    {
      SphereRun run(physical,
                    forcing,
                    level_resolution(level),
                    fixed_steps(2. * M_PI / 100.),
                    MPI_COMM_WORLD,
                    dent);
      run.bubble->integrator().run(forcing.end_time(),
                                   [](const time::StepReport &) {});
      const Nodes nodes = sorted_interface_tractions(run);
      // Inner nodes only; the surface tangent from the two neighbours.
      std::vector<std::array<double, 2>> t;
      for (unsigned int i = 1; i + 1 < nodes.size(); ++i)
        {
          const double tx = nodes[i + 1][0] - nodes[i - 1][0],
                       tz = nodes[i + 1][1] - nodes[i - 1][1],
                       l  = std::hypot(tx, tz);
          // Along the interface from north to south; n out of the bubble.
          const double nx = -tz / l, nz = tx / l;
          t.push_back({{nodes[i][2] * nx + nodes[i][3] * nz,
                        -nodes[i][2] * nz + nodes[i][3] * nx}});
        }
      levels.push_back(t);
    }
  dealii::ConvergenceTable           dented;
  std::vector<double>                difference;
  std::array<std::vector<double>, 2> dented_oscillation; // normal, tangential
  double                             dented_dynamic = 0.;
  for (const auto &t : levels.back())
    dented_dynamic =
      std::max(dented_dynamic, std::abs(t[0] + Scales(physical).P_st));
  const char *oscillation_column[2] = {"max oscillation t_n",
                                       "max oscillation t_t"};
  for (unsigned int level = 0; level < 3; ++level)
    {
      const auto &t = levels[level];
      // Inner node k of this level is inner node 2^(2-level)(k+1) - 1 of the
      // finest (every mesh labels its nodes by the same material points).
      const unsigned int stride = 1u << (2 - level);
      AssertThrow(stride * (t.size() + 1) == levels.back().size() + 1,
                  dealii::ExcInternalError());
      double                             diff = 0.;
      std::array<std::vector<double>, 2> component;
      for (unsigned int k = 0; k < t.size(); ++k)
        for (unsigned int c = 0; c < 2; ++c)
          {
            diff = std::max(diff,
                            std::abs(t[k][c] -
                                     levels.back()[stride * (k + 1) - 1][c]));
            component[c].push_back(t[k][c]);
          }
      difference.push_back(diff);
      dented.add_value("interface faces", 16u << level);
      dented.add_value("max difference to the finest", diff);
      for (unsigned int c = 0; c < 2; ++c)
        {
          dented_oscillation[c].push_back(
            node_to_node_oscillation(component[c]));
          dented.add_value(oscillation_column[c], dented_oscillation[c].back());
        }
    }
  std::cout << "dented bubble (surface frame):" << std::endl;
  out << "dented bubble (surface frame):" << std::endl;
  write_with_rates(dented,
                   {"max difference to the finest",
                    oscillation_column[0],
                    oscillation_column[1]},
                   out);
  out << "dynamic part of the dented traction max |t_n + P_st| = "
      << dented_dynamic << std::endl;
  std::cout << "dynamic part of the dented traction max |t_n + P_st| = "
            << dented_dynamic << std::endl;
  const bool dented_converges = difference[1] < difference[0];
  // A spurious multiplier mode would not shrink: both components' node-to-
  // node oscillation must fall at least like h^0.8 on each refinement.
  bool dented_shrinks = true;
  for (const auto &o : dented_oscillation)
    for (unsigned int level = 0; level + 1 < 3; ++level)
      dented_shrinks = dented_shrinks && o[level + 1] < 0.57 * o[level];
  const bool dented_smooth = dented_oscillation[0][2] < 1e-2 * dented_dynamic;
  out << "dented: traction converges to the finest mesh's: " << dented_converges
      << std::endl
      << "dented: node-to-node oscillation of both components shrinks at "
         "least like h^0.8: "
      << dented_shrinks << std::endl
      << "dented: normal component's oscillation below 1 % of the dynamic "
         "traction: "
      << dented_smooth << std::endl;
  MBSHELL_CHECK(converges && smooth && dented_converges && dented_shrinks &&
                  dented_smooth,
                "traction");
}
