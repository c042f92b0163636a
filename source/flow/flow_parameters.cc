#include <deal.II/base/parameter_handler.h>

#include <mbshell/flow/flow_parameters.h>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    const SelectionNames<FarFieldCondition> FlowParameters::far_field_names = {
      {FarFieldCondition::traction, "traction"},
      {FarFieldCondition::potential_correction, "potential correction"}};
    const SelectionNames<LinearSolverType> FlowParameters::linear_solver_names =
      {{LinearSolverType::direct, "direct"},
       {LinearSolverType::gmres, "gmres"},
       {LinearSolverType::block, "block"}};

    void
    FlowParameters::declare_parameters(ParameterHandler &prm)
    {
      const FlowParameters d;
      prm.enter_subsection("Flow");
      prm.declare_entry(
        "Far-field condition",
        selection_name(d.far_field, far_field_names),
        Patterns::Selection(selection_pattern(far_field_names)),
        "Traction -P_inf n on the outer sphere, or with the "
        "potential-flow correction P_inf + dQ/dt/(4 pi R_inf).");
      prm.declare_entry(
        "Linear solver",
        selection_name(d.linear_solver, linear_solver_names),
        Patterns::Selection(selection_pattern(linear_solver_names)),
        "direct: factorise every Newton iteration; gmres: "
        "GMRES preconditioned by a lagged factorisation, "
        "refactorised when GMRES needs too many iterations; "
        "block: GMRES with the block-triangular preconditioner "
        "(AMG velocity block, Cahouet-Chabard Schur complement).");
      prm.declare_entry("Direct solver",
                        d.direct_solver,
                        Patterns::Selection("Amesos_Klu|Amesos_Mumps"),
                        "Trilinos Amesos package for the factorisation.");
      prm.declare_entry("Newton tolerance",
                        Patterns::Tools::to_string(d.newton_tolerance),
                        Patterns::Double(1e-15, 1e-3),
                        "Max-norm of the Newton update, relative.");
      prm.declare_entry(
        "Maximum Newton iterations",
        Patterns::Tools::to_string(d.max_newton),
        Patterns::Integer(1, 100),
        "A step is rejected (and retried smaller) beyond this.");
      prm.declare_entry("Maximum GMRES iterations",
                        Patterns::Tools::to_string(d.max_gmres),
                        Patterns::Integer(1, 1000),
                        "With the gmres solver: refactorise beyond this.");
      prm.leave_subsection();
    }

    void
    FlowParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Flow");
      far_field        = parse_selection(prm.get("Far-field condition"),
                                  far_field_names,
                                  "Flow/Far-field condition");
      linear_solver    = parse_selection(prm.get("Linear solver"),
                                      linear_solver_names,
                                      "Flow/Linear solver");
      direct_solver    = prm.get("Direct solver");
      newton_tolerance = prm.get_double("Newton tolerance");
      max_newton       = prm.get_integer("Maximum Newton iterations");
      max_gmres        = prm.get_integer("Maximum GMRES iterations");
      prm.leave_subsection();
    }
  } // namespace flow
} // namespace mbshell
