#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/dynamics/dynamic_parameters.h>
#include <mbshell/dynamics/postprocessor.h>
#include <mbshell/shell/bspline_curve.h>
#include <mbshell/shell/reference_shape.h>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    const SelectionNames<Model> DynamicParameters::model_names = {
      {Model::automatic, "auto"},
      {Model::reduced, "reduced"},
      {Model::coupled, "coupled"}};

    const SelectionNames<FlowFormat> DynamicParameters::flow_format_names =
      {{FlowFormat::vtu, "vtu"}, {FlowFormat::hdf5, "hdf5"}};

    void
    DynamicParameters::add_parameters(ParameterHandler &prm)
    {
      physical.add_parameters(prm);
      shell_laws.add_parameters(prm);
      shape.add_parameters(prm, true);
      shell.add_parameters(prm);
      contact.add_parameters(prm);
      forcing.add_parameters(prm);
      mesh.add_parameters(prm);
      flow.add_parameters(prm);
      steps.add_parameters(prm);
      output.add_parameters(prm);
      prm.enter_subsection("Model");
      add_selection(
        prm,
        "Solver",
        model,
        model_names,
        "reduced: the spherical Rayleigh-Plesset model with the shell's laws "
        "(only for a perfect sphere); coupled: the axisymmetric flow solver "
        "coupled to the B-spline shell; auto: reduced when Imperfection/"
        "Location is none, coupled otherwise.");
      add_parameter(prm,
                    "Reduced model tolerance",
                    reduced_tolerance,
                    "Local error per step of the reduced model's "
                    "Dormand-Prince integrator.",
                    Patterns::Double(1e-15, 1e-3));
      prm.leave_subsection();
      prm.enter_subsection("Output");
      add_parameter(prm,
                    "Interval in periods",
                    output_interval,
                    "Shapes, fields and a progress line are written at "
                    "this interval (in forcing periods).",
                    Patterns::Double(1e-6));
      add_parameter(
        prm,
        "Checkpoint interval in periods",
        checkpoint_interval,
        "The whole state (shell, flow, mesh, BDF history, the outputs' "
        "positions) is written to checkpoint.bin at this interval (in forcing "
        "periods), at the end, and when SIGINT or SIGTERM stops the run; "
        "--resume FILE.prm continues from it (doc/checkpoints.md). 0: none.",
        Patterns::Double(0.));
      add_parameter(prm,
                    "Flow fields",
                    flow_fields,
                    "Write the liquid's velocity, pressure disturbance and "
                    "mesh displacement (flow_*.vtu, flow.pvd) at every "
                    "output of a coupled run; false leaves them out of long "
                    "runs and sweeps, whose tables and shells are written "
                    "all the same.");
      {
        std::string names;
        for (const auto &n : registered_postprocessor_names())
          names += (names.empty() ? "" : "|") + n;
        prm.add_parameter(
          "Postprocessors",
          postprocessors,
          "The outputs a run writes, each where it applies (the flow "
          "fields in coupled runs, the extreme shapes under acoustic "
          "forcing, the resonance with Resonance/Analyse step response); "
          "the default is every one (doc/dynamics-outputs.md).",
          Patterns::List(Patterns::Selection(names), 0, 100, ","));
      }
      add_selection(prm,
                    "Flow format",
                    flow_format,
                    flow_format_names,
                    "vtu: flow_NNNNN.pvtu with one .vtu per rank and "
                    "flow.pvd; hdf5: one flow_NNNNN.h5 of all ranks per "
                    "output and flow.xdmf, the run's time series (ParaView "
                    "opens it), fewer files for long runs.");
      prm.leave_subsection();
      prm.enter_subsection("Resonance");
      add_parameter(prm,
                    "Analyse step response",
                    resonance.analyse,
                    "Frequency and damping of the breathing mode from the "
                    "equivalent radius after a step (Forcing/Type = "
                    "step): resonance.csv and spectrum.csv.");
      add_parameter(prm,
                    "Case label",
                    resonance.label,
                    "The case column of resonance.csv.",
                    Patterns::Anything());
      add_parameter(prm,
                    "Zero padding factor",
                    resonance.padding,
                    "The FFT length is the power of two at or above this "
                    "times the record length (Hann window).",
                    Patterns::Integer(1, 64));
      add_parameter(prm,
                    "Skip (us)",
                    resonance.skip_us,
                    "The analysed record starts at this time.",
                    Patterns::Double(0.));
      prm.leave_subsection();
    }

    void
    DynamicParameters::check()
    {
      shell_laws.check();
      contact.check(Scales(physical));
      forcing.check();
      mesh.check();
      steps.check();
      output.check();
      using Location = shell::ReferenceShapeParameters::Location;
      if (model == Model::reduced && shape.location != Location::none)
        throw BadParameter(
          "Model/Solver",
          "reduced",
          "'coupled' or 'auto' when Imperfection/Location = " +
            selection_name(shape.location,
                           shell::ReferenceShapeParameters::location_names) +
            " (the reduced model is for a perfect sphere)");
      if (resonance.analyse && forcing.type != Forcing::Type::step)
        throw BadParameter("Resonance/Analyse step response",
                           "true",
                           "false unless Forcing/Type = step");
      if (resonance.analyse &&
          resonance.skip_us * 2. * numbers::PI * physical.frequency_MHz >=
            0.5 * forcing.end_time())
        throw BadParameter("Resonance/Skip (us)",
                           format(resonance.skip_us),
                           "less than half of the run's duration");
      model = resolved_model();
      // The shape now, so that a bad one is refused before anything is
      // written (and by --validate).
      shell::make_reference_shape(shell::BSplineCurve(shell.n_elements), shape);
      if (model == Model::coupled)
        mesh.check_fits_in_memory();
    }

    std::vector<std::string>
    DynamicParameters::outputs()
    {
      std::vector<std::string> files{"checkpoint.bin*"};
      for (const auto &entry : registered_postprocessors())
        files.insert(files.end(), entry.files.begin(), entry.files.end());
      return files;
    }

    Model
    DynamicParameters::resolved_model() const
    {
      if (model != Model::automatic)
        return model;
      return shape.location == shell::ReferenceShapeParameters::Location::none ?
               Model::reduced :
               Model::coupled;
    }
  } // namespace dynamics
} // namespace mbshell
