// Far field: the pulsating sphere R(t) = 1 + 0.1 sin t (Re = 10) in domains
// truncated at R_inf = 4, 8, 16, with the plain traction condition and with
// the potential-flow correction P_inf + dQ/dt/(4 pi R_inf). The mean
// interface pressure at t = 1 against the unbounded liquid's exact value
// p(R) = P_inf + R R'' + 3/2 R'^2: the plain condition is off by
// ~ (R^2 R'' + 2 R R'^2)/R_inf (order 1), the corrected one by the viscous
// and kinetic remainders ~ R_inf^-3 (doc/flow.md).

#include <deal.II/base/convergence_table.h>
#include <deal.II/base/mpi.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/prescribed_flow.h>

#include <cmath>
#include <fstream>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  double
  interface_pressure_error(const double                  R_inf,
                           const flow::FarFieldCondition condition)
  {
    const auto           mesh = polar_mesh(R_inf, 0.1, 1.3, 8, 1);
    flow::FlowParameters fp;
    fp.Re                          = 10.;
    fp.far_field                   = condition;
    const time::StepControl     sc = fixed_steps(0.01);
    const flow::PulsatingSphere motion(0.1);
    time::PrescribedFlow        solver_run(
      mesh, fp, sc, motion, [](double) { return 0.; }, MPI_COMM_WORLD);
    time::FlowIntegrator &solver = *solver_run.solver;
    solver.set_initial_velocity(
      flow::PulsatingSphereSolution(motion, fp.Re, R_inf, 0., condition, 0.));
    solver.run(1., [](const time::StepReport &) {});
    const double t = solver.time(), R = motion.R(t), Rd = motion.R_dot(t);
    const double exact = R * motion.R_ddot(t) + 1.5 * Rd * Rd;
    return std::abs(
      flow::mean_interface_pressure(solver.navier_stokes(), solver.solution()) -
      exact);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The errors to 1e-4 (a 0.01 % drift of the far-field error fails).
  std::ofstream             out = golden_output(1e-4, 1e-12);
  ConvergenceTable          table;
  std::vector<double>       plain, corrected;
  const std::vector<double> radii{4., 8., 16.};
  for (const double R_inf : radii)
    {
      plain.push_back(
        interface_pressure_error(R_inf, flow::FarFieldCondition::traction));
      corrected.push_back(interface_pressure_error(
        R_inf, flow::FarFieldCondition::potential_correction));
      table.add_value("R_inf", R_inf);
      table.add_value("error traction", plain.back());
      table.add_value("error corrected", corrected.back());
    }
  for (const std::string c : {"error traction", "error corrected"})
    {
      table.set_scientific(c, true);
      table.set_precision(c, 6);
      table.evaluate_convergence_rates(c,
                                       ConvergenceTable::reduction_rate_log2);
    }
  table.write_text(std::cout);
  table.write_text(out);
  const double rate_plain     = std::log2(plain[1] / plain[2]);
  const double rate_corrected = std::log2(corrected[0] / corrected[1]);
  bool         better         = true;
  for (unsigned int i = 0; i < radii.size(); ++i)
    better = better && corrected[i] < 0.05 * plain[i];
  out << "rate plain (8 -> 16) = " << rate_plain
      << ", rate corrected (4 -> 8) = " << rate_corrected << std::endl;
  out << "plain traction: rate in [0.8, 1.2]: "
      << (rate_plain > 0.8 && rate_plain < 1.2) << std::endl
      << "corrected: 20 times smaller at every R_inf: " << better << std::endl
      << "corrected: rate >= 2.5: " << (rate_corrected >= 2.5) << std::endl;
  MBSHELL_CHECK(rate_plain > 0.8 && rate_plain < 1.2, "rate " << rate_plain);
  MBSHELL_CHECK(better && rate_corrected >= 2.5, "rate " << rate_corrected);
}
