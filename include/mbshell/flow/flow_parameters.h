#ifndef mbshell_flow_flow_parameters_h
#define mbshell_flow_flow_parameters_h

#include <mbshell/core/selection.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace flow
  {
    /// The condition on the outer sphere R_inf (doc/flow.md).
    enum class FarFieldCondition
    {
      traction,            // -P_inf n
      potential_correction // -(P_inf + dQ/dt / (4 pi R_inf)) n
    };

    /// How the Newton systems are solved (flow/linear_solvers.h).
    enum class LinearSolverType
    {
      direct, // factorise every Newton iteration
      gmres,  // GMRES preconditioned by a lagged factorisation
      block,  // GMRES with the block-triangular preconditioner
      chord   // a lagged factorisation applied to the residual
    };

    /// How the interior of the mesh follows the interface (doc/flow.md).
    enum class MeshMotionType
    {
      laplace, // linear, Jacobian-stiffened Laplace extension
      winslow  // nonlinear: the Winslow functional, Newton (flow/winslow.h)
    };

    /// When the Winslow mesh is solved within a coupled time step.
    enum class MeshSolves
    {
      every_newton_iteration, // for every shell iterate
      once_per_step // for the predicted shell; Laplace-extended corrections
    };

    struct FlowParameters
    {
      static const SelectionNames<FarFieldCondition> far_field_names;
      static const SelectionNames<LinearSolverType>  linear_solver_names;
      static const SelectionNames<MeshMotionType>    mesh_motion_names;
      static const SelectionNames<MeshSolves>        mesh_solves_names;

      double            Re            = 100.;
      FarFieldCondition far_field     = FarFieldCondition::potential_correction;
      LinearSolverType  linear_solver = LinearSolverType::direct;
      /// An Amesos package name, handed to Trilinos as it is, or UMFPACK.
      std::string direct_solver = "Amesos_Klu"; // | Amesos_Mumps | UMFPACK
      /// The mesh motion's factorisation: a package, or "same as flow".
      std::string mesh_direct_solver = "same as flow";
      double      newton_tolerance   = 1e-9; // max-norm of the update
      /// Bound the first update of a step with the last step's contraction.
      bool         carry_contraction = false;
      unsigned int max_newton        = 12;
      unsigned int max_gmres         = 30;    // refactorise above this count
      double       gmres_tolerance   = 1e-10; // relative to the Newton residual
      double       block_gmres_tolerance = 1e-6; // the same, block solver
      double chord_contraction   = 0.2; // refactorise above this update ratio
      MeshMotionType mesh_motion = MeshMotionType::laplace;
      MeshSolves     mesh_solves = MeshSolves::every_newton_iteration;
      double winslow_tolerance   = 1e-10; // max-norm of the last update, R0
      double mesh_stiffening     = 1.; // cells weighted by |K_ref|^-stiffening

      /// The package that factorises the mesh motion's matrices.
      const std::string &
      mesh_factorisation() const
      {
        return mesh_direct_solver == "same as flow" ? direct_solver :
                                                      mesh_direct_solver;
      }

      /// The Flow subsection, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace flow
} // namespace mbshell

#endif
