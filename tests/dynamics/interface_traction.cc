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
// The same again on the narrow dimple of the Case I studies (exponential,
// w0 = 0.1, R0/R_sph = 0.999), on shells graded toward the poles (c = 0.6)
// with the interface faces graded alike, two per shell element (16, 32, 64
// elements). Its profile w0 exp(-theta/theta0) has a conical tip, which the
// pole-regular shell rounds within its first element: the curvature there,
// and with it the traction, grows as the elements shrink, so the checks
// apply outside the coarsest shell's two pole elements (theta > 0.181), and
// the oscillation at the tip is reported.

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
  level_resolution(const unsigned int level,
                   const unsigned int coarsest_elements = 8,
                   const double       pole_grading      = 0.)
  {
    Resolution r;
    r.shell_elements  = coarsest_elements << level;
    r.interface_faces = (2 * coarsest_elements) << level;
    r.first_cell      = 0.05 / (1u << level);
    r.pole_grading    = pole_grading;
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

  /// max over the inner entries i with first <= i < last of
  /// |v_i - (v_(i-1) + v_(i+1))/2|.
  double
  node_to_node_oscillation(const std::vector<double> &v,
                           const unsigned int         first = 1,
                           const unsigned int last = static_cast<unsigned>(-1))
  {
    double osc = 0.;
    for (unsigned int i = std::max(first, 1u); i + 1 < v.size() && i < last;
         ++i)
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

  /**
   * The traction of a dented bubble on three meshes (level_resolution)
   * against the finest, at the material points the meshes share (inner
   * nodes, surface frame), outside the polar angle tip_region: true if it
   * converges, both components' node-to-node oscillation shrinks at least
   * like h^0.8 (a spurious multiplier mode would not), and the normal one
   * is below 1 % of the dynamic part on the finest mesh.
   */
  bool
  dented_convergence(const PhysicalParameters              &physical,
                     const Forcing                         &forcing,
                     const shell::ReferenceShapeParameters &shape,
                     const unsigned int                     coarsest_elements,
                     const double                           pole_grading,
                     const double                           tip_region,
                     const std::string                     &name,
                     std::ostream                          &out)
  {
    struct Levels
    {
      std::array<std::vector<double>, 2> t; // t_n, t_t at the inner nodes
      std::vector<double>                theta;
    };
    std::vector<Levels> levels;
    for (unsigned int level = 0; level < 3; ++level)
      {
        SphereRun run(physical,
                      forcing,
                      level_resolution(level, coarsest_elements, pole_grading),
                      fixed_steps(2. * M_PI / 100.),
                      MPI_COMM_WORLD,
                      shape);
        run.bubble->integrator().run(forcing.end_time(),
                                     [](const time::StepReport &) {});
        const Nodes nodes = sorted_interface_tractions(run);
        // Inner nodes only; the surface tangent from the two neighbours.
        Levels l;
        for (unsigned int i = 1; i + 1 < nodes.size(); ++i)
          {
            const double tx = nodes[i + 1][0] - nodes[i - 1][0],
                         tz = nodes[i + 1][1] - nodes[i - 1][1],
                         h  = std::hypot(tx, tz);
            // Along the interface from north to south; n out of the bubble.
            const double nx = -tz / h, nz = tx / h;
            l.t[0].push_back(nodes[i][2] * nx + nodes[i][3] * nz);
            l.t[1].push_back(-nodes[i][2] * nz + nodes[i][3] * nx);
            l.theta.push_back(std::atan2(nodes[i][0], nodes[i][1]));
          }
        levels.push_back(l);
      }
    const Levels &finest = levels.back();
    // The dynamic part and the tip region's end on the finest mesh.
    double dynamic = 0.;
    for (const double t_n : finest.t[0])
      dynamic = std::max(dynamic, std::abs(t_n + Scales(physical).P_st));
    dealii::ConvergenceTable           table;
    std::vector<double>                difference;
    std::array<std::vector<double>, 2> oscillation; // normal, tangential
    const char *oscillation_column[2] = {"max oscillation t_n",
                                         "max oscillation t_t"};
    for (unsigned int level = 0; level < 3; ++level)
      {
        const Levels &l = levels[level];
        // Inner node k of this level is inner node 2^(2-level)(k+1) - 1 of the
        // finest (every mesh labels its nodes by the same material points).
        const unsigned int stride = 1u << (2 - level);
        AssertThrow(stride * (l.theta.size() + 1) == finest.theta.size() + 1,
                    dealii::ExcInternalError());
        // The inner nodes outside the tip region on both hemispheres' ends.
        unsigned int first = 0, last = l.theta.size();
        while (first < last && l.theta[first] < tip_region)
          ++first;
        while (last > first && l.theta[last - 1] > M_PI - tip_region)
          --last;
        double diff = 0.;
        for (unsigned int k = first; k < last; ++k)
          for (unsigned int c = 0; c < 2; ++c)
            diff =
              std::max(diff,
                       std::abs(l.t[c][k] - finest.t[c][stride * (k + 1) - 1]));
        difference.push_back(diff);
        table.add_value("interface faces", (2 * coarsest_elements) << level);
        table.add_value("max difference to the finest", diff);
        for (unsigned int c = 0; c < 2; ++c)
          {
            oscillation[c].push_back(
              node_to_node_oscillation(l.t[c], first, last));
            table.add_value(oscillation_column[c], oscillation[c].back());
          }
        if (tip_region > 0.)
          table.add_value("tip: max oscillation t_n",
                          node_to_node_oscillation(l.t[0], 1, first + 1));
      }
    const std::string        title = name == "dented" ? "dented bubble" : name;
    std::vector<std::string> columns{"max difference to the finest",
                                     oscillation_column[0],
                                     oscillation_column[1]};
    if (tip_region > 0.)
      columns.push_back("tip: max oscillation t_n");
    for (std::ostream *s : {static_cast<std::ostream *>(&std::cout),
                            static_cast<std::ostream *>(&out)})
      {
        *s << title << " (surface frame";
        if (tip_region > 0.)
          *s << ", theta > " << tip_region << " outside the tip";
        *s << "):" << std::endl;
      }
    write_with_rates(table, columns, out);
    for (std::ostream *s : {static_cast<std::ostream *>(&std::cout),
                            static_cast<std::ostream *>(&out)})
      *s << "dynamic part of the " << name
         << " traction max |t_n + P_st| = " << dynamic << std::endl;
    const bool converges = difference[1] < difference[0];
    bool       shrinks   = true;
    for (const auto &o : oscillation)
      for (unsigned int level = 0; level + 1 < 3; ++level)
        shrinks = shrinks && o[level + 1] < 0.57 * o[level];
    const bool smooth = oscillation[0][2] < 1e-2 * dynamic;
    out << name << ": traction converges to the finest mesh's: " << converges
        << std::endl
        << name
        << ": node-to-node oscillation of both components shrinks at "
           "least like h^0.8: "
        << shrinks << std::endl
        << name
        << ": normal component's oscillation below 1 % of the dynamic "
           "traction: "
        << smooth << std::endl;
    return converges && shrinks && smooth;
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
  const bool broad_dent =
    dented_convergence(physical, forcing, dent, 8, 0., 0., "dented", out);
  shell::ReferenceShapeParameters dimple;
  dimple.location            = shell::ReferenceShapeParameters::Location::north;
  const double tip_region    = dimple.theta_of_xi(2. / 16.);
  const bool   narrow_dimple = dented_convergence(physical,
                                                forcing,
                                                dimple,
                                                16,
                                                dimple.pole_grading,
                                                tip_region,
                                                "Case I dimple",
                                                out);
  MBSHELL_CHECK(converges && smooth && broad_dent && narrow_dimple, "traction");
}
