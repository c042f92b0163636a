#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/dynamics/dynamic_parameters.h>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    const SelectionNames<Model> DynamicParameters::model_names = {
      {Model::automatic, "auto"},
      {Model::reduced, "reduced"},
      {Model::coupled, "coupled"}};

    void
    DynamicParameters::declare_parameters(ParameterHandler &prm)
    {
      const DynamicParameters d;
      PhysicalParameters::declare_parameters(prm);
      shell::ReferenceShapeParameters::declare_parameters(prm, true);
      shell::ShellDiscretisation::declare_parameters(prm);
      Forcing::declare_parameters(prm);
      flow::ExteriorMeshParameters::declare_parameters(prm);
      flow::FlowParameters::declare_parameters(prm);
      time::StepControl::declare_parameters(prm);
      OutputParameters::declare_parameters(prm, d.output.directory);
      prm.enter_subsection("Model");
      prm.declare_entry(
        "Solver",
        selection_name(d.model, model_names),
        Patterns::Selection(selection_pattern(model_names)),
        "reduced: the spherical Rayleigh-Plesset model with the shell's laws "
        "(only for a perfect sphere); coupled: the axisymmetric flow solver "
        "coupled to the B-spline shell; auto: reduced when Imperfection/"
        "Location is none, coupled otherwise.");
      prm.declare_entry("Reduced model tolerance",
                        Patterns::Tools::to_string(d.reduced_tolerance),
                        Patterns::Double(1e-15, 1e-3),
                        "Local error per step of the reduced model's "
                        "Dormand-Prince integrator.");
      prm.leave_subsection();
      prm.enter_subsection("Output");
      prm.declare_entry("Interval in periods",
                        Patterns::Tools::to_string(d.output_interval),
                        Patterns::Double(1e-6),
                        "Shapes, fields and a progress line are written at "
                        "this interval (in forcing periods).");
      prm.leave_subsection();
    }

    void
    DynamicParameters::parse_parameters(ParameterHandler &prm)
    {
      physical.parse_parameters(prm);
      shape.parse_parameters(prm, true);
      shell.parse_parameters(prm);
      forcing.parse_parameters(prm);
      mesh.parse_parameters(prm);
      flow.parse_parameters(prm);
      steps.parse_parameters(prm);
      output.parse_parameters(prm);
      prm.enter_subsection("Model");
      model = parse_selection(prm.get("Solver"), model_names, "Model/Solver");
      reduced_tolerance = prm.get_double("Reduced model tolerance");
      prm.leave_subsection();
      prm.enter_subsection("Output");
      output_interval = prm.get_double("Interval in periods");
      prm.leave_subsection();
      using Location = shell::ReferenceShapeParameters::Location;
      if (model == Model::reduced && shape.location != Location::none)
        throw BadParameter(
          "Model/Solver",
          "reduced",
          "'coupled' or 'auto' when Imperfection/Location = " +
            selection_name(shape.location,
                           shell::ReferenceShapeParameters::location_names) +
            " (the reduced model is for a perfect sphere)");
      model = resolved_model();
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
