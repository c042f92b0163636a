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

#include <deal.II/base/convergence_table.h>

#include <algorithm>
#include <fstream>

#include "../tests.h"
#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                            out("output");
  const PhysicalParameters                 physical;
  Forcing                                  forcing;
  forcing.amplitude = 0.5;
  forcing.periods   = 0.1;
  dealii::ConvergenceTable table;
  std::vector<double>      deviation, oscillation;
  double                   dynamic = 0.;
  for (unsigned int level = 0; level < 3; ++level)
    {
      Resolution r;
      r.shell_elements  = 8u << level;
      r.interface_faces = 16u << level;
      r.first_cell      = 0.05 / (1u << level);
      SphereRun run(
        physical, forcing, r, fixed_steps(2. * M_PI / 100.), MPI_COMM_WORLD);
      double R_old = 1., R = 1., dt = 0.;
      run.bubble->integrator().run(forcing.end_time(),
                                   [&](const time::StepReport &s) {
                                     R_old = R;
                                     R     = run.bubble->equivalent_radius();
                                     dt    = s.dt;
                                   });
      const auto &solver = run.bubble->integrator();
      auto        nodes =
        solver.navier_stokes().interface_tractions(solver.last_step_data(),
                                                   solver.solution());
      const double P_G =
        run.bubble->coupling().gas_pressure(run.bubble->shape());
      const auto   bubble = run.reduced_model();
      const double t_n_expected =
        -P_G + 2. *
                 (bubble.membrane_tension(R, (R - R_old) / dt) +
                  run.scene.material.inv_We) /
                 R;
      dynamic = std::abs(t_n_expected + run.scales.P_st);
      // Along the interface from the north pole.
      std::sort(nodes.begin(), nodes.end(), [](const auto &a, const auto &b) {
        return std::atan2(a[0], a[1]) < std::atan2(b[0], b[1]);
      });
      // The pole nodes sit on the axis, where the x row is the reaction of
      // the symmetry condition u_x = 0, not a traction: left out.
      nodes.erase(nodes.begin());
      nodes.pop_back();
      std::vector<double> t_n(nodes.size());
      double              dev = 0., osc = 0.;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        {
          const double norm = std::hypot(nodes[i][0], nodes[i][1]);
          const double nx = nodes[i][0] / norm, nz = nodes[i][1] / norm;
          t_n[i]           = nodes[i][2] * nx + nodes[i][3] * nz;
          const double t_t = -nodes[i][2] * nz + nodes[i][3] * nx;
          dev = std::max({dev, std::abs(t_n[i] - t_n_expected), std::abs(t_t)});
        }
      for (unsigned int i = 1; i + 1 < t_n.size(); ++i)
        osc = std::max(osc, std::abs(t_n[i] - 0.5 * (t_n[i - 1] + t_n[i + 1])));
      deviation.push_back(dev);
      oscillation.push_back(osc);
      table.add_value("interface faces", 16u << level);
      table.add_value("max traction deviation", dev);
      table.add_value("max node-to-node oscillation", osc);
    }
  for (const auto *c :
       {"max traction deviation", "max node-to-node oscillation"})
    {
      table.set_scientific(c, true);
      table.set_precision(c, 2);
      table.evaluate_convergence_rates(
        c, "interface faces", dealii::ConvergenceTable::reduction_rate_log2, 1);
    }
  table.write_text(std::cout);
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
  MBSHELL_CHECK(converges && smooth, "traction");
}
