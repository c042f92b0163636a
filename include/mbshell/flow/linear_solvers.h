#ifndef mbshell_flow_linear_solvers_h
#define mbshell_flow_linear_solvers_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/flow_parameters.h>

#include <memory>
#include <vector>

namespace mbshell
{
  namespace flow
  {
    /**
     * The matrices of one Newton system: the Jacobian and, for the block
     * preconditioner, the velocity block and the x-weighted pressure mass
     * and Laplace matrices (pressure indices shifted by the number of
     * velocity dofs).
     */
    struct SystemMatrices
    {
      dealii::TrilinosWrappers::SparseMatrix jacobian;
      /// 0 unless the block matrices are assembled.
      unsigned int n_velocity = 0;
      /// The coupling unknowns after the fluid ones (the last rank's).
      unsigned int                           n_extra = 0;
      dealii::TrilinosWrappers::SparseMatrix velocity_block, pressure_mass,
        pressure_laplace;
      /// Near null space of the velocity block (one constant per
      /// component) over the locally owned velocity rows.
      std::vector<std::vector<bool>> velocity_modes;
      /// 2/Re, the viscosity of the Schur-complement approximation.
      double viscosity = 0.;
      /// Whether the next assembly fills the block matrices (set from
      /// LinearSolverStrategy::needs_block_matrices before it).
      bool assemble_blocks = false;
    };

    /**
     * A way to solve the Newton systems J du = rhs, chosen once from
     * FlowParameters::linear_solver (make_linear_solver). a0 is the BDF
     * coefficient J was assembled with (about 1/dt).
     */
    class LinearSolverStrategy
    {
    public:
      virtual ~LinearSolverStrategy() = default;
      /// A new time step with coefficient a0 begins: a strategy that lags
      /// a factorisation drops it when the step has changed much.
      virtual void
      new_step(const double /*a0*/)
      {
      }
      /// Whether the next solve needs the Jacobian of the current iterate
      /// (a chord iteration assembles the residual alone while it keeps
      /// its factorisation).
      virtual bool
      needs_jacobian() const
      {
        return true;
      }
      /// Whether the next solve needs the block matrices of the current
      /// iterate (a strategy that keeps its preconditioner does not).
      virtual bool
      needs_block_matrices() const
      {
        return false;
      }
      /// Numeric factorisations of the Jacobian so far.
      virtual unsigned int
      factorisations() const
      {
        return 0;
      }
      /// Solve; returns the number of linear iterations (1 for a direct
      /// solve). Without needs_jacobian(), m holds an older Jacobian.
      virtual unsigned int
      solve(const SystemMatrices                        &m,
            dealii::TrilinosWrappers::MPI::Vector       &du,
            const dealii::TrilinosWrappers::MPI::Vector &rhs,
            const double                                 a0) = 0;
    };

    std::unique_ptr<LinearSolverStrategy>
    make_linear_solver(const FlowParameters &p);
  } // namespace flow
} // namespace mbshell

#endif
