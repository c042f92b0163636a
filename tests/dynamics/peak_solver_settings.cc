// The fast solver settings of the swimming-peak runs against tight ones, on
// the dimpled Case I bubble at 1.7 MHz, eps = 0.8, through its first strong
// compression (1.25 periods, V/V0 down to about 0.7, the dimple inverting;
// coarse mesh: 16 shell elements, 32 graded faces, BDF3 at T/100):
//  * tight: the Winslow mesh solved for every Newton iterate to 1e-10,
//    GMRES to 1e-8 with the lagged factorisation, Newton to 1e-8;
//  * the mesh solved once per step (Laplace-extended corrections);
//  * + the chord iteration (residual-only assembly, lagged factorisation);
//  * + the Winslow mesh to 1e-4, refactorisation when an update exceeds
//    0.4 times the one before, Newton to 1e-5;
//  * + the first update of a step bounded by the last step's contraction
//    (the peak prm's settings), which must not cost Newton iterations (at
//    T/100 on this mesh it saves one in 349; the peak run saves 8 %).
// Each setting must change V/V0, z_cm and the north pole's position by less
// than a tenth of what halving the step (T/100 -> T/200) changes; the mesh
// must stay on the shell (its enclosed volume as close to the shell's as
// with the tight settings),
// and the mesh must be solved once per step.

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <iomanip>
#include <string>
#include <vector>

#include "../tests.h"
#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  struct Trace
  {
    std::vector<double> t, V, z_cm, z_north;
    double              max_volume_mismatch = 0.;
    unsigned int        steps = 0, newton = 0, mesh_solves = 0;
  };

  dynamics::DynamicParameters
  peak_parameters(const unsigned int steps_per_period)
  {
    dynamics::DynamicParameters p;
    p.physical.frequency_MHz = 1.7;
    p.forcing.amplitude      = 0.8;
    p.forcing.periods        = 1.25;
    p.shape.location         = shell::ReferenceShapeParameters::Location::north;
    p.shell.n_elements       = 16;
    p.mesh.outer_radius      = 10.;
    p.mesh.interface_faces   = 32;
    p.mesh.first_cell        = 0.05;
    p.mesh.growth            = 1.3;
    p.mesh.pole_grading      = p.shape.pole_grading;
    p.flow.mesh_motion       = flow::MeshMotionType::winslow;
    p.flow.direct_solver     = "Amesos_Mumps";
    p.flow.linear_solver     = flow::LinearSolverType::gmres;
    p.flow.gmres_tolerance   = 1e-8;
    p.flow.newton_tolerance  = 1e-8;
    p.flow.winslow_tolerance = 1e-10;
    p.steps                  = fixed_steps(2. * M_PI / steps_per_period);
    p.steps.order            = 3;
    p.steps.startup_halvings = 3;
    p.model                  = dynamics::Model::coupled;
    p.output.test_mode       = true;
    return p;
  }

  /// z of the north pole (xi = 0) of the shell curve.
  double
  north_pole_z(const shell::BSplineCurve    &curve,
               const dealii::Vector<double> &q)
  {
    return shell::BSplineCurve::evaluate_local(curve.gather(q, 0),
                                               0.,
                                               curve.element_length())
      .z;
  }

  Trace
  run(const dynamics::DynamicParameters &p)
  {
    dynamics::DynamicRun run(p, MPI_COMM_WORLD);
    time::CoupledBubble &bubble = run.coupled_bubble();
    const auto          &model  = run.scene().model;
    Trace                trace;
    bubble.integrator().run(
      p.forcing.end_time(), [&](const time::StepReport &r) {
        const auto q = bubble.shape();
        trace.t.push_back(r.t);
        trace.V.push_back(model.volume(q) / model.reference_volume());
        trace.z_cm.push_back(model.centroid_z(q));
        trace.z_north.push_back(north_pole_z(model.curve(), q));
        trace.max_volume_mismatch =
          std::max(trace.max_volume_mismatch, r.volume_mismatch);
        ++trace.steps;
        trace.newton += r.newton_iterations;
      });
    trace.mesh_solves = bubble.integrator().mesh_motion().solves();
    return trace;
  }

  /// max over the step times a and b share of |a - b| for each traced
  /// quantity (b may take smaller steps).
  std::vector<double>
  differences(const Trace &a, const Trace &b)
  {
    std::vector<double> d(3, 0.);
    unsigned int        j = 0, common = 0;
    for (unsigned int i = 0; i < a.steps; ++i)
      {
        while (j + 1 < b.steps && b.t[j] < a.t[i] - 1e-9)
          ++j;
        if (std::abs(a.t[i] - b.t[j]) > 1e-9)
          continue;
        ++common;
        d[0] = std::max(d[0], std::abs(a.V[i] - b.V[j]));
        d[1] = std::max(d[1], std::abs(a.z_cm[i] - b.z_cm[j]));
        d[2] = std::max(d[2], std::abs(a.z_north[i] - b.z_north[j]));
      }
    MBSHELL_CHECK(common + 4 >= a.steps, "too few common step times");
    return d;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The checks exactly; the step's effect to 5 %.
  std::ofstream out = golden_output(5e-2, 1e-12);

  const auto  tight_p            = peak_parameters(100);
  const Trace tight              = run(tight_p);
  auto        fine_p             = tight_p;
  fine_p.steps                   = fixed_steps(2. * M_PI / 200);
  fine_p.steps.order             = 3;
  fine_p.steps.startup_halvings  = 3;
  const Trace               fine = run(fine_p);
  const std::vector<double> step = differences(tight, fine);
  const double V_min = *std::min_element(tight.V.begin(), tight.V.end());
  std::cout << "tight settings: min V/V0 = " << V_min
            << "; halving the step changes V/V0, z_cm, z_north by " << step[0]
            << ", " << step[1] << ", " << step[2] << std::endl;
  out << "strong compression (min V/V0 < 0.8): " << (V_min < 0.8) << std::endl;
  out << std::setprecision(2) << "halving the step changes V/V0 by " << step[0]
      << ", z_cm by " << step[1] << ", z_north by " << step[2] << std::endl;
  MBSHELL_CHECK(V_min < 0.8, "no strong compression: min V/V0 " << V_min);
  std::cout << "tight settings: max |V_mesh - V_shell| / V_shell = "
            << tight.max_volume_mismatch << std::endl;

  struct Setting
  {
    std::string                                        name;
    std::function<void(dynamics::DynamicParameters &)> change;
  };
  const std::vector<Setting> settings = {
    {"mesh once per step",
     [](auto &p) { p.flow.mesh_solves = flow::MeshSolves::once_per_step; }},
    {"+ chord",
     [](auto &p) {
       p.flow.mesh_solves   = flow::MeshSolves::once_per_step;
       p.flow.linear_solver = flow::LinearSolverType::chord;
     }},
    {"+ Winslow 1e-4, chord contraction 0.4, Newton 1e-5",
     [](auto &p) {
       p.flow.mesh_solves       = flow::MeshSolves::once_per_step;
       p.flow.linear_solver     = flow::LinearSolverType::chord;
       p.flow.winslow_tolerance = 1e-4;
       p.flow.chord_contraction = 0.4;
       p.flow.newton_tolerance  = 1e-5;
     }},
    {"+ the first update bounded", [](auto &p) {
       p.flow.mesh_solves       = flow::MeshSolves::once_per_step;
       p.flow.linear_solver     = flow::LinearSolverType::chord;
       p.flow.winslow_tolerance = 1e-4;
       p.flow.chord_contraction = 0.4;
       p.flow.newton_tolerance  = 1e-5;
       p.flow.carry_contraction = true;
     }}};
  unsigned int previous_newton = 0;
  for (const auto &s : settings)
    {
      auto p = tight_p;
      s.change(p);
      const Trace               trace = run(p);
      const std::vector<double> d     = differences(trace, tight);
      bool                      below = true;
      for (unsigned int k = 0; k < 3; ++k)
        below = below && d[k] < 0.1 * step[k];
      // The mesh interpolates the shell at its nodes: the same mismatch as
      // the tight run's (a mesh lagging by a Newton correction would not).
      const bool on_shell =
        trace.max_volume_mismatch < 1.05 * tight.max_volume_mismatch + 1e-9;
      const bool one_solve_per_step =
        trace.mesh_solves <= trace.steps + 1; // + the initial mesh
      std::cout << s.name << ": changes V/V0, z_cm, z_north by " << d[0] << ", "
                << d[1] << ", " << d[2] << "; max volume mismatch "
                << trace.max_volume_mismatch << "; " << trace.mesh_solves
                << " mesh solves, " << trace.newton << " Newton iterations for "
                << trace.steps << " steps" << std::endl;
      out << s.name << ": below a tenth of the step's effect: " << below
          << ", mesh on the shell: " << on_shell
          << ", one mesh solve per step: " << one_solve_per_step << std::endl;
      MBSHELL_CHECK(below && on_shell && one_solve_per_step, s.name);
      if (s.name == "+ the first update bounded")
        {
          out << s.name << ": no more Newton iterations: "
              << (trace.newton <= previous_newton) << std::endl;
          MBSHELL_CHECK(trace.newton <= previous_newton,
                        trace.newton << " Newton iterations, "
                                     << previous_newton << " without");
        }
      previous_newton = trace.newton;
    }
}
