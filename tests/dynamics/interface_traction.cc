// Stability of the multiplier: the liquid's traction on the bubble at the
// interface nodes (the reaction of the no-slip constraint per unit area)
// after a tenth of a period of the Case I bubble driven at 1 MHz, eps = 0.5
// (fixed steps T/100), on three meshes (shell elements and interface faces
// doubled, first cell halved).
// * The sphere: the massless shell balances the traction, so its normal
//   component must be the uniform
//     t_n = -P_G + 2 (tau + tau_v + 1/We) / R
//   of the reduced model's laws at the bubble's R and dR/dt, and its
//   tangential component zero. Checked: the max deviation from that
//   converges under refinement, and the node-to-node oscillation (the
//   deviation of each node from the mean of its neighbours) does too, and is
//   below 1 % of the traction's dynamic part (t_n + P_st) on the finest mesh.
// * The north-dimpled bubble, whose traction varies along the interface:
//   the traction vector at the material points shared by all three meshes
//   (every 2nd/4th node of the finer ones) converges to the finest mesh's,
//   and the node-to-node oscillation shrinks and is below 1 % of the dynamic
//   part on the finest mesh.
// The nodal traction is the reaction over the row-sum lumped x-weighted
// trace length, which for the Q2 trace leaves a vertex/mid-side alternation
// of the order of the lumping error; the two pole nodes (on the axis) are
// left out.

#include <deal.II/base/convergence_table.h>

#include <algorithm>
#include <array>
#include <fstream>

#include "../tests.h"
#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  using Nodes = std::vector<std::array<double, 4>>; // x, z, t_x, t_z

  /// Runs to the end of the forcing and returns the nodal tractions from
  /// the north pole to the south pole without the poles; observe(R) sees
  /// the equivalent radius after every step.
  Nodes
  run_and_get_tractions(SphereRun                         &run,
                        const Forcing                     &forcing,
                        const std::function<void(double)> &observe = {})
  {
    run.bubble->integrator().run(forcing.end_time(),
                                 [&](const time::StepReport &) {
                                   if (observe)
                                     observe(run.bubble->equivalent_radius());
                                 });
    const auto &solver = run.bubble->integrator();
    Nodes       nodes =
      solver.navier_stokes().interface_tractions(solver.last_step_data(),
                                                 solver.solution());
    std::sort(nodes.begin(), nodes.end(), [](const auto &a, const auto &b) {
      return std::atan2(a[0], a[1]) < std::atan2(b[0], b[1]);
    });
    // On the axis the x row is the reaction of u_x = 0, not a traction.
    nodes.erase(nodes.begin());
    nodes.pop_back();
    return nodes;
  }

  /// max over the inner nodes of |t_i - (t_(i-1) + t_(i+1))/2| of the
  /// component values(i).
  double
  node_to_node_oscillation(const std::vector<double> &values)
  {
    double osc = 0.;
    for (unsigned int i = 1; i + 1 < values.size(); ++i)
      osc =
        std::max(osc,
                 std::abs(values[i] - 0.5 * (values[i - 1] + values[i + 1])));
    return osc;
  }

  Resolution
  level_resolution(const unsigned int level)
  {
    Resolution r;
    r.shell_elements  = 8u << level;
    r.interface_faces = 16u << level;
    r.first_cell      = 0.05 / (1u << level);
    return r;
  }

  void
  write_table(dealii::ConvergenceTable       &table,
              const std::vector<std::string> &columns)
  {
    for (const auto &c : columns)
      {
        table.set_scientific(c, true);
        table.set_precision(c, 2);
        table.evaluate_convergence_rates(
          c,
          "interface faces",
          dealii::ConvergenceTable::reduction_rate_log2,
          1);
      }
    table.write_text(std::cout);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                            out("output");
  const PhysicalParameters                 physical;
  Forcing                                  forcing;
  forcing.amplitude = 0.5;
  forcing.periods   = 0.1;
  const double dt   = 2. * M_PI / 100.;

  // The sphere against the uniform balance of its massless shell.
  dealii::ConvergenceTable table;
  std::vector<double>      deviation, oscillation;
  double                   dynamic = 0.;
  for (unsigned int level = 0; level < 3; ++level)
    {
      SphereRun    run(physical,
                    forcing,
                    level_resolution(level),
                    fixed_steps(dt),
                    MPI_COMM_WORLD);
      double       R_old = 1., R = 1.;
      const Nodes  nodes = run_and_get_tractions(run, forcing, [&](double r) {
        R_old = R;
        R     = r;
      });
      const double P_G =
        run.bubble->coupling().gas_pressure(run.bubble->shape());
      const auto   bubble = run.reduced_model();
      const double t_n_expected =
        -P_G + 2. *
                 (bubble.membrane_tension(R, (R - R_old) / dt) +
                  run.scene.material.inv_We) /
                 R;
      dynamic = std::abs(t_n_expected + run.scales.P_st);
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
  std::cout << "sphere:" << std::endl;
  write_table(table,
              {"max traction deviation", "max node-to-node oscillation"});
  std::cout << "dynamic part of the traction |t_n + P_st| = " << dynamic
            << std::endl;
  const bool converges =
    deviation[2] < deviation[1] && deviation[1] < deviation[0];
  const bool smooth =
    oscillation[2] < oscillation[1] && oscillation[2] < 1e-2 * dynamic;

  // The dimpled bubble against its finest mesh, at the shared nodes.
  shell::ReferenceShapeParameters dimple;
  dimple.location = "north";
  std::vector<Nodes> levels;
  for (unsigned int level = 0; level < 3; ++level)
    {
      SphereRun run(physical,
                    forcing,
                    level_resolution(level),
                    fixed_steps(dt),
                    MPI_COMM_WORLD,
                    dimple);
      levels.push_back(run_and_get_tractions(run, forcing));
    }
  dealii::ConvergenceTable dimpled;
  std::vector<double>      difference, dimpled_oscillation;
  double                   dimpled_dynamic = 0.;
  for (const auto &node : levels.back())
    dimpled_dynamic =
      std::max(dimpled_dynamic,
               std::abs((node[2] * node[0] + node[3] * node[1]) /
                          std::hypot(node[0], node[1]) +
                        Scales(physical).P_st));
  for (unsigned int level = 0; level < 3; ++level)
    {
      const Nodes &nodes = levels[level];
      // Node k of this level (poles removed: node k+1 with them) is node
      // 2^(2-level) (k+1) - 1 of the finest.
      const unsigned int stride = 1u << (2 - level);
      AssertThrow(stride * (nodes.size() + 1) == levels.back().size() + 1,
                  dealii::ExcInternalError());
      double              diff = 0.;
      std::vector<double> t_x(nodes.size()), t_z(nodes.size());
      for (unsigned int k = 0; k < nodes.size(); ++k)
        {
          const auto &fine = levels.back()[stride * (k + 1) - 1];
          diff             = std::max({diff,
                                       std::abs(nodes[k][2] - fine[2]),
                                       std::abs(nodes[k][3] - fine[3])});
          t_x[k]           = nodes[k][2];
          t_z[k]           = nodes[k][3];
        }
      difference.push_back(diff);
      dimpled_oscillation.push_back(
        std::max(node_to_node_oscillation(t_x), node_to_node_oscillation(t_z)));
      dimpled.add_value("interface faces", 16u << level);
      if (level < 2)
        dimpled.add_value("max difference to the finest", diff);
      else
        dimpled.add_value("max difference to the finest", std::string("-"));
      dimpled.add_value("max node-to-node oscillation",
                        dimpled_oscillation.back());
    }
  std::cout << "dimpled bubble:" << std::endl;
  dimpled.set_scientific("max node-to-node oscillation", true);
  dimpled.set_precision("max node-to-node oscillation", 2);
  dimpled.evaluate_convergence_rates(
    "max node-to-node oscillation",
    "interface faces",
    dealii::ConvergenceTable::reduction_rate_log2,
    1);
  dimpled.set_scientific("max difference to the finest", true);
  dimpled.set_precision("max difference to the finest", 2);
  dimpled.write_text(std::cout);
  std::cout << "dynamic part of the dimpled traction max |t_n + P_st| = "
            << dimpled_dynamic << std::endl;
  const bool dimpled_converges = difference[1] < difference[0];
  const bool dimpled_smooth = dimpled_oscillation[2] < dimpled_oscillation[1] &&
                              dimpled_oscillation[1] < dimpled_oscillation[0] &&
                              dimpled_oscillation[2] < 1e-2 * dimpled_dynamic;

  out << "sphere: traction deviation from the shell balance decreases under "
         "refinement: "
      << converges << std::endl
      << "sphere: node-to-node oscillation decreases and is below 1 % of the "
         "dynamic traction: "
      << smooth << std::endl
      << "dimpled: traction converges to the finest mesh's: "
      << dimpled_converges << std::endl
      << "dimpled: node-to-node oscillation decreases and is below 1 % of the "
         "dynamic traction: "
      << dimpled_smooth << std::endl;
  MBSHELL_CHECK(converges && smooth && dimpled_converges && dimpled_smooth,
                "traction");
}
