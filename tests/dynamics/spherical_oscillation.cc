// The coupled flow-shell solver on the perfect Case I sphere driven at
// 1 MHz (eps = 0.1 and 0.5, three periods) against the reduced spherical
// model (same shell laws and gas, DOPRI to 1e-11): the maximum of
// |R(t) - R_reduced(t)| over the run, in units of R0.
//  * time: fixed BDF2 steps, 50/100/200 per period on one mesh; the error is
//    dominated by the time step and must fall at order >= 1.7 and be below
//    1e-3 at 200 steps per period;
//  * BDF3 (eps = 0.1, with the start-up ramp of 3 halvings): 25/50/100
//    steps per period; the error must fall at order >= 2.5 and be below
//    BDF2's at 200 steps per period at 100 (half the steps); the same with
//    the chord iteration instead of GMRES must give the same errors;
//  * mesh: at 100 steps per period over half a period, the shell elements
//    and the fluid mesh refined together (global refinement of the fluid
//    mesh) against the finest of three levels (the same time discretisation,
//    so the time error cancels); the difference must fall at order >= 1.5.

#include <deal.II/base/convergence_table.h>

#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>

#include "../tests.h"
#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  /// max |R - R_reduced| at the given steps per period with the step
  /// control from make_steps(dt), as a convergence table under the label
  /// (to the screen and the golden output).
  std::vector<double>
  time_convergence(
    const PhysicalParameters                          &physical,
    const Forcing                                     &forcing,
    const std::vector<unsigned int>                   &steps_per_period,
    const std::function<time::StepControl(double dt)> &make_steps,
    const std::string                                 &label,
    std::ostream                                      &out,
    const flow::LinearSolverType linear_solver = flow::LinearSolverType::gmres)
  {
    dealii::ConvergenceTable table;
    std::vector<double>      errors;
    for (const unsigned int n : steps_per_period)
      {
        SphereRun    run(physical,
                      forcing,
                      Resolution(),
                      make_steps(2. * M_PI / n),
                      MPI_COMM_WORLD,
                      {},
                      linear_solver);
        const double e = max_radius_error(run, forcing);
        errors.push_back(e);
        table.add_value("steps per period", n);
        table.add_value("max |R - R_reduced|", e);
      }
    table.set_scientific("max |R - R_reduced|", true);
    table.set_precision("max |R - R_reduced|", 6);
    table.evaluate_convergence_rates(
      "max |R - R_reduced|",
      "steps per period",
      dealii::ConvergenceTable::reduction_rate_log2,
      1);
    std::cout << label << std::endl;
    table.write_text(std::cout);
    out << label << std::endl;
    table.write_text(out);
    return errors;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Errors to 1e-4 relative: the Newton error that the stopping test
  // leaves (below 1e-9 |u|inf) moves the smallest by 2e-5, a change of the
  // scheme moves them by much more.
  std::ofstream            out = golden_output(1e-4, 1e-12);
  const PhysicalParameters physical; // Case I at 1 MHz

  for (const double eps : {0.1, 0.5})
    {
      Forcing forcing;
      forcing.amplitude = eps;
      forcing.periods   = 3.;
      std::ostringstream label;
      label << "eps = " << eps;
      const std::vector<double> errors = time_convergence(
        physical, forcing, {50u, 100u, 200u}, fixed_steps, label.str(), out);
      const double order = std::log2(errors[1] / errors[2]);
      out << "eps = " << eps << ": time order >= 1.7: " << (order >= 1.7)
          << ", error below 1e-3 at 200 steps per period: "
          << (errors[2] < 1e-3) << std::endl;
      MBSHELL_CHECK(order >= 1.7, "time order " << order);
      MBSHELL_CHECK(errors[2] < 1e-3, "error " << errors[2]);
    }

  // BDF3 on the same run, with GMRES on a lagged factorisation and with
  // the chord iteration (both to the Newton tolerance 1e-9): the chord
  // solves the same equations, so the errors must agree to 1e-3 of
  // themselves and keep the order.
  {
    Forcing forcing;
    forcing.amplitude = 0.1;
    forcing.periods   = 3.;
    const auto bdf3   = [](const double dt) {
      time::StepControl steps = fixed_steps(dt);
      steps.order             = 3;
      steps.startup_halvings  = 3;
      return steps;
    };
    const std::vector<double> errors = time_convergence(
      physical, forcing, {25u, 50u, 100u}, bdf3, "BDF3, eps = 0.1", out);
    const double order = std::log2(errors[1] / errors[2]);
    out << "BDF3: order >= 2.5: " << (order >= 2.5)
        << ", below BDF2 at 200 steps per period (1.21e-4) at 100: "
        << (errors[2] < 1.21e-4) << std::endl;
    MBSHELL_CHECK(order >= 2.5, "BDF3 order " << order);
    MBSHELL_CHECK(errors[2] < 1.21e-4, "BDF3 error " << errors[2]);

    const std::vector<double> chord =
      time_convergence(physical,
                       forcing,
                       {25u, 50u, 100u},
                       bdf3,
                       "BDF3 with the chord iteration, eps = 0.1",
                       out,
                       flow::LinearSolverType::chord);
    const double chord_order = std::log2(chord[1] / chord[2]);
    bool         same        = true;
    for (unsigned int k = 0; k < chord.size(); ++k)
      same = same && std::abs(chord[k] - errors[k]) < 1e-3 * errors[k];
    out << "BDF3 with the chord iteration: order >= 2.5: "
        << (chord_order >= 2.5)
        << ", errors as with GMRES to 1e-3 of themselves: " << same
        << std::endl;
    MBSHELL_CHECK(chord_order >= 2.5 && same, "chord iteration");
  }

  // Mesh self-convergence at a fixed time discretisation.
  Forcing forcing;
  forcing.amplitude = 0.1;
  forcing.periods   = 0.5;
  std::vector<std::vector<double>> radii;
  const unsigned int               levels = 3;
  for (unsigned int level = 0; level < levels; ++level)
    {
      Resolution r;
      r.shell_elements  = 4u << level;
      r.interface_faces = 8;
      r.refinements     = level;
      r.first_cell      = 0.1;
      r.growth          = 1.6;
      SphereRun run(
        physical, forcing, r, fixed_steps(2. * M_PI / 100.), MPI_COMM_WORLD);
      radii.emplace_back();
      max_radius_error(run, forcing, [&](double, double R) {
        radii.back().push_back(R);
      });
    }
  dealii::ConvergenceTable table;
  std::vector<double>      differences;
  for (unsigned int level = 0; level + 1 < levels; ++level)
    {
      double d = 0.;
      for (unsigned int i = 0; i < radii[level].size(); ++i)
        d = std::max(d, std::abs(radii[level][i] - radii.back()[i]));
      differences.push_back(d);
      table.add_value("shell elements", 4u << level);
      table.add_value("max |R - R_finest|", d);
    }
  table.set_scientific("max |R - R_finest|", true);
  table.set_precision("max |R - R_finest|", 6);
  table.evaluate_convergence_rates(
    "max |R - R_finest|",
    "shell elements",
    dealii::ConvergenceTable::reduction_rate_log2,
    1);
  table.write_text(std::cout);
  out << "mesh (eps = 0.1, half a period, 100 steps per period)" << std::endl;
  table.write_text(out);
  const double order = std::log2(differences[0] / differences[1]);
  out << "mesh: order >= 1.5: " << (order >= 1.5) << std::endl;
  MBSHELL_CHECK(order >= 1.5, "mesh order " << order);
}
