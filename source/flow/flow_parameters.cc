#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/parameters.h>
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
       {LinearSolverType::block, "block"},
       {LinearSolverType::chord, "chord"}};
    const SelectionNames<MeshMotionType> FlowParameters::mesh_motion_names = {
      {MeshMotionType::laplace, "laplace"},
      {MeshMotionType::winslow, "winslow"}};
    const SelectionNames<MeshSolves> FlowParameters::mesh_solves_names = {
      {MeshSolves::every_newton_iteration, "every Newton iteration"},
      {MeshSolves::once_per_step, "once per step"}};

    void
    FlowParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Flow");
      add_selection(prm,
                    "Far-field condition",
                    far_field,
                    far_field_names,
                    "Traction -P_inf n on the outer sphere, or with the "
                    "potential-flow correction P_inf + dQ/dt/(4 pi R_inf).");
      add_selection(prm,
                    "Linear solver",
                    linear_solver,
                    linear_solver_names,
                    "direct: factorise every Newton iteration; gmres: "
                    "GMRES preconditioned by a lagged factorisation, "
                    "refactorised when GMRES needs too many iterations; "
                    "block: GMRES with the block-triangular preconditioner "
                    "(AMG velocity block, Cahouet-Chabard Schur complement); "
                    "chord: the lagged factorisation applied to the "
                    "residual, which alone is assembled, refactorised when "
                    "the iteration contracts by less than Chord contraction "
                    "(doc/flow.md).");
      add_parameter(prm,
                    "Chord contraction",
                    chord_contraction,
                    "With the chord solver: refactorise when an update "
                    "is larger than this fraction of the one before.",
                    Patterns::Double(1e-3, 0.9));
      add_parameter(prm,
                    "Direct solver",
                    direct_solver,
                    "The sparse direct factorisation: a Trilinos Amesos "
                    "package, or UMFPACK (called directly; one rank only).",
                    Patterns::Selection("Amesos_Klu|Amesos_Mumps|UMFPACK"));
      add_parameter(
        prm,
        "Mesh direct solver",
        mesh_direct_solver,
        "The factorisation of the mesh motion (the Laplace matrix, the "
        "Winslow Hessian): same as flow, or its own package. On one rank "
        "UMFPACK solves these symmetric systems faster than MUMPS "
        "(doc/benchmarks.md).",
        Patterns::Selection("same as flow|Amesos_Klu|Amesos_Mumps|UMFPACK"));
      add_parameter(
        prm,
        "Newton tolerance",
        newton_tolerance,
        "Bound on the error left by Newton, relative: max-norm of the update over max(1, max-norm of the iterate) in each block (velocity, pressure, shell) apart.",
        Patterns::Double(1e-15, 1e-3));
      add_parameter(
        prm,
        "Bound the first update",
        carry_contraction,
        "Whether the first update of a time step is bounded by the "
        "contraction measured at the end of the step before (as RADAU5 "
        "does), so that a step whose predictor is within the tolerance "
        "takes one iteration; otherwise the first update is its own bound "
        "and every step takes two iterations or more.",
        Patterns::Bool());
      add_parameter(prm,
                    "Maximum Newton iterations",
                    max_newton,
                    "A step is rejected (and retried smaller) beyond this.",
                    Patterns::Integer(1, 100));
      add_parameter(prm,
                    "Maximum GMRES iterations",
                    max_gmres,
                    "With the gmres solver: refactorise beyond this.",
                    Patterns::Integer(1, 1000));
      add_parameter(prm,
                    "GMRES tolerance",
                    gmres_tolerance,
                    "With the gmres solver: the linear residual of each "
                    "Newton update relative to the nonlinear residual "
                    "(an inexact Newton method: the Newton iteration "
                    "contracts by about this factor, or by its own rate "
                    "if that is slower).",
                    Patterns::Double(1e-14, 0.5));
      add_parameter(prm,
                    "Block GMRES tolerance",
                    block_gmres_tolerance,
                    "With the block solver: the linear residual of each "
                    "Newton update relative to the nonlinear residual.",
                    Patterns::Double(1e-14, 0.5));
      add_selection(prm,
                    "Mesh motion",
                    mesh_motion,
                    mesh_motion_names,
                    "How the liquid mesh follows the bubble: laplace, a "
                    "linear stiffened Laplace extension (factorised once); "
                    "winslow, the nonlinear Winslow (inverse-harmonic) "
                    "functional, which keeps the cells' shapes and cannot "
                    "fold a cell (doc/flow.md).");
      add_selection(
        prm,
        "Mesh motion solves",
        mesh_solves,
        mesh_solves_names,
        "With a coupled shell and Flow/Mesh motion = winslow: every Newton "
        "iteration, the mesh is the Winslow minimiser for the shell "
        "iterate; once per step, the mesh is solved for the predicted shell "
        "and follows the Newton corrections of the shell (and the converged "
        "shell) by the Laplace extension of their change (doc/flow.md).");
      add_parameter(prm,
                    "Winslow tolerance",
                    winslow_tolerance,
                    "Max-norm of the last Newton update of the Winslow "
                    "mesh (units of R0). The interior mesh enters the "
                    "solution only through the cells' geometry and the "
                    "mesh velocity, so 1e-8 leaves a mesh-velocity error "
                    "of about a0 1e-8 (doc/flow.md).",
                    Patterns::Double(1e-14, 1e-4));
      add_parameter(prm,
                    "Mesh stiffening",
                    mesh_stiffening,
                    "Cells weighted by |K_ref|^-stiffening in the mesh "
                    "motion, so that the small cells at the bubble deform "
                    "least (0: unweighted).",
                    Patterns::Double(0., 3.));
      prm.leave_subsection();
    }
  } // namespace flow
} // namespace mbshell
