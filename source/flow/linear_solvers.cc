#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_solver.h>

#include <mbshell/flow/block_preconditioner.h>
#include <mbshell/flow/direct_factorisation.h>
#include <mbshell/flow/linear_solvers.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;
    using TrilinosWrappers::MPI::Vector;

    namespace
    {
      /// A sparse direct factorisation of the Jacobian that can be kept
      /// (its symbolic analysis is kept for good: the pattern is fixed).
      class Factorisation
      {
      public:
        explicit Factorisation(const std::string &package)
          : factors(package)
        {
        }
        void
        factorise(const TrilinosWrappers::SparseMatrix &J, const double a0)
        {
          factors.factorise(J);
          factorised_a0 = a0;
        }
        bool
        exists() const
        {
          return factors.exists();
        }
        /// A factorisation of a step more than 25 % away is dropped.
        void
        drop_if_step_changed(const double a0)
        {
          if (exists() && std::abs(a0 - factorised_a0) > 0.25 * std::abs(a0))
            factors.drop();
        }
        unsigned int
        count() const
        {
          return factors.factorisations();
        }
        /// As a preconditioner.
        void
        vmult(Vector &dst, const Vector &src) const
        {
          factors.solve(dst, src);
        }

      private:
        DirectFactorisation factors;
        double              factorised_a0 = 0.;
      };

      /// A strategy that keeps a factorisation of the Jacobian (to solve
      /// with, to precondition with, or to fall back on).
      class FactorisingStrategy : public LinearSolverStrategy
      {
      public:
        explicit FactorisingStrategy(const FlowParameters &p)
          : factorisation(p.direct_solver)
        {
        }
        unsigned int
        factorisations() const override
        {
          return factorisation.count();
        }

      protected:
        Factorisation factorisation;
      };

      /// GMRES to the control's tolerance with the preconditioner P; if it
      /// does not converge, a fresh factorisation solves instead. Returns
      /// the iterations (GMRES's, plus one for the fallback).
      template <typename Preconditioner>
      unsigned int
      gmres_or_factorise(SolverControl        &control,
                         const unsigned int    restart,
                         const SystemMatrices &m,
                         Vector               &du,
                         const Vector         &rhs,
                         const Preconditioner &P,
                         Factorisation        &fallback,
                         const double          a0)
      {
        SolverGMRES<Vector> gmres(control,
                                  SolverGMRES<Vector>::AdditionalData(restart));
        du = 0.;
        try
          {
            gmres.solve(m.jacobian, du, rhs, P);
            return control.last_step();
          }
        catch (const SolverControl::NoConvergence &)
          {
            fallback.factorise(m.jacobian, a0);
            fallback.vmult(du, rhs);
            return control.last_step() + 1;
          }
      }

      class DirectSolve : public FactorisingStrategy
      {
      public:
        explicit DirectSolve(const FlowParameters &p)
          : FactorisingStrategy(p)
        {
        }
        unsigned int
        solve(const SystemMatrices &m,
              Vector               &du,
              const Vector         &rhs,
              const double          a0) override
        {
          factorisation.factorise(m.jacobian, a0);
          factorisation.vmult(du, rhs);
          return 1;
        }
      };

      /// GMRES preconditioned by a lagged factorisation, refactorised when
      /// GMRES needs more than max_gmres iterations or the step changed.
      class LaggedFactorisationGMRES : public FactorisingStrategy
      {
      public:
        explicit LaggedFactorisationGMRES(const FlowParameters &p)
          : FactorisingStrategy(p)
          , max_iterations(p.max_gmres)
          , tolerance(p.gmres_tolerance)
        {
        }
        void
        new_step(const double a0) override
        {
          factorisation.drop_if_step_changed(a0);
        }
        unsigned int
        solve(const SystemMatrices &m,
              Vector               &du,
              const Vector         &rhs,
              const double          a0) override
        {
          if (!factorisation.exists())
            {
              factorisation.factorise(m.jacobian, a0);
              factorisation.vmult(du, rhs);
              return 1;
            }
          SolverControl control(max_iterations, tolerance * rhs.l2_norm());
          // deal.II's default restart length.
          return gmres_or_factorise(
            control, 30, m, du, rhs, factorisation, factorisation, a0);
        }

      private:
        const unsigned int max_iterations;
        const double       tolerance;
      };

      /// The chord (simplified Newton) iteration: the last factorisation
      /// applied to the residual of the current iterate, across Newton
      /// iterations and steps. It is refactorised from the current
      /// Jacobian at the start, when the step changed much, and after an
      /// update larger than the contraction factor times the one before
      /// (the factorisation no longer describes the system).
      class Chord : public FactorisingStrategy
      {
      public:
        explicit Chord(const FlowParameters &p)
          : FactorisingStrategy(p)
          , contraction(p.chord_contraction)
        {
        }
        void
        new_step(const double a0) override
        {
          factorisation.drop_if_step_changed(a0);
          // The first update of a step measures the predictor, not the
          // factorisation.
          previous_norm = std::numeric_limits<double>::infinity();
        }
        bool
        needs_jacobian() const override
        {
          return !factorisation.exists() || refactorise;
        }
        unsigned int
        solve(const SystemMatrices &m,
              Vector               &du,
              const Vector         &rhs,
              const double          a0) override
        {
          if (needs_jacobian())
            {
              factorisation.factorise(m.jacobian, a0);
              refactorise = false;
            }
          factorisation.vmult(du, rhs);
          const double norm = du.linfty_norm();
          if (norm > contraction * previous_norm)
            refactorise = true;
          previous_norm = norm;
          return 1;
        }

      private:
        const double contraction;
        double       previous_norm = std::numeric_limits<double>::infinity();
        bool         refactorise   = false;
      };

      /// GMRES with the block-triangular preconditioner (doc/flow.md),
      /// with a factorisation as the fallback while it is not robust. The
      /// preconditioner (its AMG hierarchies, whose set-up costs several
      /// times the iterations) is kept across Newton iterations and steps
      /// and rebuilt from the current block matrices when the step changed
      /// by more than 25 % or GMRES needed more than 1.5 times (plus five)
      /// the iterations of the first solve after the last build.
      class BlockPreconditionedGMRES : public FactorisingStrategy
      {
      public:
        explicit BlockPreconditionedGMRES(const FlowParameters &p)
          : FactorisingStrategy(p)
          , max_iterations(std::max(p.max_gmres, 300u))
          , tolerance(p.block_gmres_tolerance)
        {
        }
        void
        new_step(const double a0) override
        {
          if (preconditioner && std::abs(a0 - built_a0) > 0.25 * std::abs(a0))
            rebuild = true;
        }
        bool
        needs_block_matrices() const override
        {
          return !preconditioner || rebuild;
        }
        unsigned int
        solve(const SystemMatrices &m,
              Vector               &du,
              const Vector         &rhs,
              const double          a0) override
        {
          const bool fresh = needs_block_matrices();
          if (fresh)
            {
              preconditioner.reset();
              preconditioner = std::make_unique<CoupledBlockPreconditioner>(
                m.jacobian,
                std::make_unique<BlockSchurPreconditioner>(m.jacobian,
                                                           m.velocity_block,
                                                           m.pressure_mass,
                                                           m.pressure_laplace,
                                                           m.viscosity,
                                                           a0,
                                                           m.velocity_modes),
                m.n_extra);
              built_a0 = a0;
              rebuild  = false;
            }
          SolverControl      control(max_iterations, tolerance * rhs.l2_norm());
          const unsigned int iterations = gmres_or_factorise(
            control, 100, m, du, rhs, *preconditioner, factorisation, a0);
          if (fresh)
            fresh_iterations = iterations;
          else if (iterations > 1.5 * fresh_iterations + 5)
            rebuild = true;
          return iterations;
        }

      private:
        const unsigned int                          max_iterations;
        const double                                tolerance;
        std::unique_ptr<CoupledBlockPreconditioner> preconditioner;
        double                                      built_a0         = 0.;
        unsigned int                                fresh_iterations = 0;
        bool                                        rebuild          = false;
      };
    } // namespace

    std::unique_ptr<LinearSolverStrategy>
    make_linear_solver(const FlowParameters &p)
    {
      switch (p.linear_solver)
        {
          case LinearSolverType::direct:
            return std::make_unique<DirectSolve>(p);
          case LinearSolverType::gmres:
            return std::make_unique<LaggedFactorisationGMRES>(p);
          case LinearSolverType::block:
            return std::make_unique<BlockPreconditionedGMRES>(p);
          case LinearSolverType::chord:
            return std::make_unique<Chord>(p);
        }
      return nullptr;
    }
  } // namespace flow
} // namespace mbshell
