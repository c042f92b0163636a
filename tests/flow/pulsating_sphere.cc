// Pulsating sphere R(t) = 1 + a sin t (a = 0.1 and 0.3) with the plain
// traction condition at R_inf: the discrete solution against the exact
// truncated solution (flow::PulsatingSphereSolution, doc/flow.md).
// Space: velocity and pressure L2 errors over three meshes (Q2/Q1 give
// orders 3 and 2) at a time step small enough not to matter. Time: BDF2
// on one mesh, the interface pressure against the step halved (order 2).

#include <deal.II/base/convergence_table.h>
#include <deal.II/base/mpi.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/prescribed_flow.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  struct Result
  {
    flow::FlowErrors errors;
    double           interface_pressure;
    unsigned int     steps;
  };

  Result
  run(const double       amplitude,
      const unsigned int refinements,
      const double       dt,
      const double       t_end)
  {
    const auto           mesh = polar_mesh(5., 0.1, 1.3, 8, refinements);
    flow::FlowParameters fp;
    fp.Re                          = 10.;
    fp.far_field                   = flow::FarFieldCondition::traction;
    const time::StepControl     sc = fixed_steps(dt);
    const flow::PulsatingSphere motion(amplitude);
    time::PrescribedFlow        solver_run(
      mesh, fp, sc, motion, [](double) { return 0.; }, MPI_COMM_WORLD);
    time::FlowIntegrator &solver = *solver_run.solver;
    solver.set_initial_velocity(
      flow::PulsatingSphereSolution(motion,
                                    fp.Re,
                                    mesh.outer_radius,
                                    0.,
                                    flow::FarFieldCondition::traction,
                                    0.));
    Result r;
    r.steps = 0;
    solver.run(t_end, [&](const time::StepReport &) { ++r.steps; });
    const flow::PulsatingSphereSolution exact(motion,
                                              fp.Re,
                                              mesh.outer_radius,
                                              0.,
                                              flow::FarFieldCondition::traction,
                                              solver.time());
    r.errors =
      flow::flow_errors(solver.navier_stokes(), solver.solution(), exact);
    r.interface_pressure =
      flow::mean_interface_pressure(solver.navier_stokes(), solver.solution());
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Errors to 1e-4 relative: a change of the discretisation or of the
  // far-field condition moves them far more.
  std::ofstream out = golden_output(1e-4, 1e-13);
  for (const double a : {0.1, 0.3})
    {
      ConvergenceTable    table;
      std::vector<Result> results;
      for (const unsigned int k : {0u, 1u, 2u})
        {
          results.push_back(run(a, k, 2e-3, 0.1));
          const Result &r = results.back();
          table.add_value("refinements", k);
          table.add_value("u_L2", r.errors.velocity_L2);
          table.add_value("p_L2", r.errors.pressure_L2);
          table.add_value("p_interface_max", r.errors.interface_pressure_max);
        }
      for (const std::string c : {"u_L2", "p_L2", "p_interface_max"})
        {
          table.set_scientific(c, true);
          table.set_precision(c, 6);
          table.evaluate_convergence_rates(
            c, ConvergenceTable::reduction_rate_log2);
        }
      std::cout << "amplitude " << a << ", space (dt = 2e-3, t = 0.1)"
                << std::endl;
      table.write_text(std::cout);
      out << "amplitude " << a << ", space (dt = 2e-3, t = 0.1)" << std::endl;
      table.write_text(out);
      const double order_u = std::log2(results[1].errors.velocity_L2 /
                                       results[2].errors.velocity_L2);
      const double order_p = std::log2(results[1].errors.pressure_L2 /
                                       results[2].errors.pressure_L2);
      out << "amplitude " << a
          << ": velocity order >= 2.7: " << (order_u >= 2.7)
          << ", pressure order >= 1.8: " << (order_p >= 1.8) << std::endl;
      MBSHELL_CHECK(order_u >= 2.7 && order_p >= 1.8,
                    "orders " << order_u << " " << order_p);
    }

  // Time: BDF2 self-convergence of the interface pressure at t = 0.8.
  ConvergenceTable    table;
  std::vector<double> p, dts{0.08, 0.04, 0.02, 0.01};
  for (const double dt : dts)
    p.push_back(run(0.3, 1, dt, 0.8).interface_pressure);
  for (unsigned int i = 0; i + 1 < p.size(); ++i)
    {
      table.add_value("dt", dts[i]);
      table.add_value("|p(dt) - p(dt/2)|", std::abs(p[i] - p[i + 1]));
    }
  table.set_scientific("|p(dt) - p(dt/2)|", true);
  table.set_precision("|p(dt) - p(dt/2)|", 6);
  table.evaluate_convergence_rates("|p(dt) - p(dt/2)|",
                                   ConvergenceTable::reduction_rate_log2);
  std::cout << "amplitude 0.3, time (1 refinement, t = 0.8)" << std::endl;
  table.write_text(std::cout);
  const unsigned int k = p.size() - 1;
  const double       order =
    std::log2(std::abs(p[k - 2] - p[k - 1]) / std::abs(p[k - 1] - p[k]));
  out << "amplitude 0.3, time (1 refinement, t = 0.8)" << std::endl;
  table.write_text(out);
  out << "time order >= 1.8: " << (order >= 1.8) << std::endl;
  MBSHELL_CHECK(order >= 1.8, "time order " << order);
}
