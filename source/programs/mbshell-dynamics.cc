// mbshell-dynamics: the response of a coated microbubble to a far-field
// pressure signal (model.md §7, §10.2-10.5). A perfectly spherical scene runs
// the reduced spherical model; a scene whose symmetry is broken runs the
// coupled flow-shell solver.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <mbshell/core/command_line.h>
#include <mbshell/core/exceptions.h>
#include <mbshell/core/forcing.h>
#include <mbshell/core/physical_parameters.h>
#include <mbshell/core/progress.h>
#include <mbshell/core/timing.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/navier_stokes.h>
#include <mbshell/flow/shell_coupling.h>
#include <mbshell/postprocess/flow_output.h>
#include <mbshell/postprocess/shape_output.h>
#include <mbshell/postprocess/time_series.h>
#include <mbshell/reduced/spherical_bubble.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/static_scene.h>
#include <mbshell/time/bdf.h>
#include <mbshell/time/coupled_bubble.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

using namespace dealii;
using namespace mbshell;

namespace
{
  struct RunParameters
  {
    std::string  solver            = "auto"; // auto | reduced | coupled
    double       reduced_tolerance = 1e-11;
    unsigned int n_elements        = 32;
    unsigned int n_quadrature      = 5;
    double       output_interval   = 0.1; // forcing periods
    std::string  output_directory  = "output-dynamics";
    bool         test_mode         = false;
  };

  void
  declare(ParameterHandler &prm)
  {
    PhysicalParameters::declare_parameters(prm);
    shell::ReferenceShapeParameters::declare_parameters(prm);
    Forcing::declare_parameters(prm);
    flow::ExteriorMeshParameters::declare_parameters(prm);
    flow::FlowParameters::declare_parameters(prm);
    time::StepControl::declare_parameters(prm);
    prm.enter_subsection("Imperfection");
    prm.declare_entry("Location",
                      "none",
                      Patterns::Selection("none|north|both"),
                      "none: the perfect sphere; north: a dimple at the north "
                      "pole (asymmetric); both: dimples at both poles.");
    prm.leave_subsection();
    prm.enter_subsection("Shell");
    prm.declare_entry("Number of elements",
                      "32",
                      Patterns::Integer(4, 1024),
                      "Cubic B-spline elements from pole to pole.");
    prm.declare_entry("Quadrature points per element",
                      "5",
                      Patterns::Integer(3, 12),
                      "Gauss points per element.");
    prm.leave_subsection();
    prm.enter_subsection("Model");
    prm.declare_entry(
      "Solver",
      "auto",
      Patterns::Selection("auto|reduced|coupled"),
      "reduced: the spherical Rayleigh-Plesset model with the shell's laws "
      "(only for a perfect sphere); coupled: the axisymmetric flow solver "
      "coupled to the B-spline shell; auto: reduced when Imperfection/"
      "Location is none, coupled otherwise.");
    prm.declare_entry("Reduced model tolerance",
                      "1e-11",
                      Patterns::Double(1e-15, 1e-3),
                      "Local error per step of the reduced model's "
                      "Dormand-Prince integrator.");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.declare_entry("Directory",
                      "output-dynamics",
                      Patterns::FileName(Patterns::FileName::output),
                      "Everything is written here.");
    prm.declare_entry("Interval in periods",
                      "0.1",
                      Patterns::Double(1e-6),
                      "Shapes, fields and a progress line are written at "
                      "this interval (in forcing periods).");
    prm.declare_entry("Test mode",
                      "false",
                      Patterns::Bool(),
                      "Suppress wall times (deterministic output for tests).");
    prm.leave_subsection();
  }

  RunParameters
  parse(ParameterHandler &prm, shell::ReferenceShapeParameters &shape)
  {
    RunParameters p;
    prm.enter_subsection("Imperfection");
    shape.location = prm.get("Location");
    prm.leave_subsection();
    prm.enter_subsection("Shell");
    p.n_elements   = prm.get_integer("Number of elements");
    p.n_quadrature = prm.get_integer("Quadrature points per element");
    prm.leave_subsection();
    prm.enter_subsection("Model");
    p.solver            = prm.get("Solver");
    p.reduced_tolerance = prm.get_double("Reduced model tolerance");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    p.output_directory = prm.get("Directory");
    p.output_interval  = prm.get_double("Interval in periods");
    p.test_mode        = prm.get_bool("Test mode");
    prm.leave_subsection();
    if (p.solver == "auto")
      p.solver = (shape.location == "none") ? "reduced" : "coupled";
    if (p.solver == "reduced" && shape.location != "none")
      throw BadParameter("Model/Solver",
                         "reduced",
                         "'coupled' or 'auto' when Imperfection/Location = " +
                           shape.location +
                           " (the reduced model is for a perfect sphere)");
    if (p.output_directory.empty())
      throw BadParameter("Output/Directory", "", "a non-empty path");
    return p;
  }

  /**
   * The reduced spherical model: the radius from the Rayleigh-Plesset
   * equation, the shell curve R q_ref for the shape diagnostics and output.
   */
  int
  run_reduced(const statics::StaticScene &scene,
              const Scales               &scales,
              const PhysicalParameters   &physical,
              const Forcing              &forcing,
              const RunParameters        &p)
  {
    const double P_G0 = scene.shape.initial_gas_pressure(scales.P_st,
                                                         1. / scales.We,
                                                         scales.gamma);
    const reduced::SphericalBubble bubble(scene.material,
                                          scales.Re,
                                          scales.gamma,
                                          P_G0);
    reduced::RadialState           start;
    if (forcing.initial_state == "static")
      start.R = bubble.equilibrium_radius(
        scales.P_st * (1. + forcing.initial_overpressure()));
    reduced::RadialIntegrator integ(
      bubble, forcing, scales.P_st, start, p.reduced_tolerance);

    const auto                   &model = scene.model;
    const double                  z_cm0 = model.centroid_z(scene.shape.q);
    postprocess::TimeSeriesWriter series(p.output_directory + "/timeseries.csv",
                                         scales);
    const double                  t_end = forcing.end_time();
    const double                  um    = scales.length * 1e6;
    const ProgressReport          progress(std::cout,
                                  t_end,
                                  scales.time * 1e6,
                                  p.test_mode);
    std::vector<std::pair<double, std::string>> shells;
    const double interval = 2. * M_PI * p.output_interval;
    unsigned int n_output = 0;
    double       dt       = 0.;
    while (true)
      {
        const reduced::RadialState &y = integ.state();
        Vector<double>              q(scene.shape.q);
        q *= y.R; // R q_ref: the discrete sphere of radius R
        postprocess::BubbleState s = postprocess::shape_state(model, q, z_cm0);
        s.t                        = y.t;
        s.P_G                      = bubble.gas_pressure(y.R);
        s.dt                       = dt;
        series.write(s);
        if (y.t >= n_output * interval - 1e-12 * interval || y.t >= t_end)
          {
            const std::string base =
              "shell-" + Utilities::int_to_string(n_output, 5);
            postprocess::write_shape(model,
                                     q,
                                     um,
                                     p.output_directory + "/" + base);
            shells.emplace_back(y.t * scales.time * 1e6, base + ".vtu");
            postprocess::write_pvd(p.output_directory + "/shell.pvd", shells);
            progress.line(y.t);
            ++n_output;
          }
        if (y.t >= t_end)
          break;
        dt = integ.step(std::min(t_end, n_output * interval));
      }
    std::cout << "reduced model: " << integ.n_steps()
              << " steps, final R = " << integ.state().R * physical.R0_um
              << " um" << std::endl;
    return 0;
  }
  /// The shell's initial shape: stress-free, or the static equilibrium at
  /// the initial overpressure (reached in small load steps).
  Vector<double>
  initial_shape(const statics::StaticScene &scene, const Forcing &forcing)
  {
    Vector<double> q(scene.shape.q);
    const double   eps0 = forcing.initial_overpressure();
    if (eps0 == 0.)
      return q;
    const unsigned int n =
      std::max(1, static_cast<int>(std::ceil(std::abs(eps0) / 0.02)));
    for (unsigned int k = 1; k <= n; ++k)
      if (scene.problem.solve(q, eps0 * k / n, statics::NewtonSettings()) <= 0)
        throw SolverFailure("no static equilibrium found on the way to the "
                            "initial overpressure Forcing/Initial eps = " +
                            std::to_string(eps0) +
                            " (at eps = " + std::to_string(eps0 * k / n) + ")");
    return q;
  }

  /// The coupled flow-shell solver.
  int
  run_coupled(const statics::StaticScene            &scene,
              const shell::ReferenceShapeParameters &shape_prm,
              const Scales                          &scales,
              const Forcing                         &forcing,
              const flow::ExteriorMeshParameters    &mesh_prm,
              const flow::FlowParameters            &flow_prm,
              const time::StepControl               &steps,
              const RunParameters                   &p)
  {
    const MPI_Comm        comm = MPI_COMM_WORLD;
    const bool            root = Utilities::MPI::this_mpi_process(comm) == 0;
    const double          P_G0 = scene.shape.initial_gas_pressure(scales.P_st,
                                                         1. / scales.We,
                                                         scales.gamma);
    const Vector<double>  q0   = initial_shape(scene, forcing);
    time::CoupledBubble   bubble(scene.model,
                               shape_prm,
                               P_G0,
                               scales,
                               forcing,
                               mesh_prm,
                               flow_prm,
                               steps,
                               q0,
                               comm);
    time::FlowIntegrator &solver        = bubble.integrator();
    const flow::ShellCoupling &coupling = bubble.coupling();

    if (root)
      std::cout << "coupled solver: "
                << solver.navier_stokes().dof_handler().n_dofs()
                << " fluid unknowns + " << coupling.n_extra()
                << " shell unknowns" << std::endl;
    TimerOutput timer(root && !p.test_mode ? std::cout : std::cerr,
                      p.test_mode ? TimerOutput::never : TimerOutput::summary,
                      TimerOutput::wall_times);
    solver.set_timer(&timer);

    const auto                                    &model = scene.model;
    const double                                   z_cm0 = model.centroid_z(q0);
    const double                                   um    = scales.length * 1e6;
    const double                                   t_end = forcing.end_time();
    std::unique_ptr<postprocess::TimeSeriesWriter> series;
    if (root)
      series = std::make_unique<postprocess::TimeSeriesWriter>(
        p.output_directory + "/timeseries.csv", scales);
    std::ostringstream   sink;
    const ProgressReport progress(root ? std::cout : sink,
                                  t_end,
                                  scales.time * 1e6,
                                  p.test_mode);
    std::vector<std::pair<double, std::string>> shells, fields;
    const double interval = 2. * M_PI * p.output_interval;
    unsigned int n_output = 0;

    auto record = [&](const time::StepReport *report) {
      const auto               scope = timed_section(&timer, "output");
      const auto              &ns    = solver.navier_stokes();
      const Vector<double>     q     = ns.extra_values(solver.solution());
      postprocess::BubbleState s = postprocess::shape_state(model, q, z_cm0);
      s.t                        = solver.time();
      s.P_G                      = coupling.gas_pressure(q);
      if (report)
        {
          const auto forces =
            ns.interface_integrals(solver.last_step_data(), solver.solution());
          s.F_P        = forces.F_P;
          s.F_V        = forces.F_V;
          s.dt         = report->dt;
          s.newton_its = report->newton_iterations;
          s.linear_its = report->linear_iterations;
        }
      if (root)
        series->write(s);
      if (s.t >= n_output * interval - 1e-9 * interval || s.t >= t_end)
        {
          const double t_us = s.t * scales.time * 1e6;
          fields.emplace_back(
            t_us,
            postprocess::write_flow_fields(ns,
                                           solver.mesh_motion(),
                                           solver.solution(),
                                           p.output_directory,
                                           n_output));
          if (root)
            {
              const std::string base =
                "shell-" + Utilities::int_to_string(n_output, 5);
              postprocess::write_shape(model,
                                       q,
                                       um,
                                       p.output_directory + "/" + base);
              shells.emplace_back(t_us, base + ".vtu");
              postprocess::write_pvd(p.output_directory + "/shell.pvd", shells);
              postprocess::write_pvd(p.output_directory + "/flow.pvd", fields);
            }
          progress.line(s.t);
          ++n_output;
        }
    };
    record(nullptr);
    unsigned int n_steps = 0, n_rejected = 0;
    solver.run(t_end, [&](const time::StepReport &r) {
      ++n_steps;
      n_rejected += r.rejections;
      record(&r);
    });
    if (root)
      std::cout << "coupled solver: " << n_steps << " steps (" << n_rejected
                << " rejected), final V/V0 = "
                << model.volume(
                     solver.navier_stokes().extra_values(solver.solution())) /
                     model.reference_volume()
                << std::endl;
    return 0;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      ParameterHandler prm;
      declare(prm);
      const CommandLine cl =
        parse_command_line(argc, argv, "mbshell-dynamics", prm);
      if (cl.action == CommandLine::Action::done)
        return 0;
      if (cl.action == CommandLine::Action::usage)
        return 2;
      const bool validate     = (cl.action == CommandLine::Action::validate);
      const std::string &file = cl.file;
      PhysicalParameters physical;
      physical.parse_parameters(prm);
      shell::ReferenceShapeParameters shape_prm;
      shape_prm.parse_parameters(prm);
      Forcing forcing;
      forcing.parse_parameters(prm);
      flow::ExteriorMeshParameters mesh_prm;
      mesh_prm.parse_parameters(prm);
      flow::FlowParameters flow_prm;
      flow_prm.parse_parameters(prm);
      time::StepControl steps;
      steps.parse_parameters(prm);
      const RunParameters p = parse(prm, shape_prm);
      if (validate)
        {
          std::cout << file << ": valid" << std::endl;
          return 0;
        }

      // Nothing is written before the whole file has been checked.
      std::filesystem::create_directories(p.output_directory);
      {
        std::ofstream used(p.output_directory + "/parameters.prm");
        prm.print_parameters(used, ParameterHandler::PRM);
      }
      const Scales               scales(physical);
      const shell::BSplineCurve  curve(p.n_elements);
      const statics::StaticScene scene(curve,
                                       scales,
                                       shape_prm,
                                       p.n_quadrature);
      std::cout << "mbshell-dynamics: " << p.solver << " solver, "
                << forcing.type << " forcing eps = " << forcing.amplitude
                << " at " << physical.frequency_MHz << " MHz, "
                << forcing.periods << " periods" << std::endl;
      if (p.solver == "reduced")
        return run_reduced(scene, scales, physical, forcing, p);
      return run_coupled(
        scene, shape_prm, scales, forcing, mesh_prm, flow_prm, steps, p);
    }
  catch (const SolverFailure &e)
    {
      std::cerr << "mbshell-dynamics: solver failure: " << e.what()
                << "\nThe output written so far is kept." << std::endl;
      return 3;
    }
  catch (const std::exception &e)
    {
      std::cerr << "mbshell-dynamics: error: " << e.what() << std::endl;
      return 1;
    }
}
