#ifndef mbshell_statics_static_problem_h
#define mbshell_statics_static_problem_h

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <mbshell/shell/shell_model.h>

#include <vector>

namespace mbshell
{
  namespace statics
  {
    struct NewtonSettings
    {
      double       tolerance      = 1e-10; // max-norm of residual and update
      unsigned int max_iterations = 15;

      /**
       * Whether the iterate after an update (max-norm) has converged: the
       * update is below the tolerance and so is the residual it was
       * computed from (within 1e3), or the iteration contracts, theta =
       * update / previous_update < 1/2, and the estimated error of the new
       * iterate, theta / (1 - theta) update (Deuflhard), is below the
       * tolerance. The second test saves the last Jacobian of a
       * quadratically converging Newton. previous_update < 0: first update.
       */
      bool
      converged(const double update,
                const double previous_update,
                const double residual) const
      {
        if (update < tolerance && residual < 1e3 * tolerance)
          return true;
        if (previous_update <= 0.)
          return false;
        const double theta = update / previous_update;
        return theta < 0.5 && theta / (1. - theta) * update < tolerance;
      }
    };

    /// Eigenvalues of the constrained Jacobian in the L^2 metric.
    struct Stability
    {
      /// The lowest eigenvalues, ascending: at least 8 (all if fewer), and
      /// at least one non-negative one (or all of them); all if asked.
      std::vector<double>                 eigenvalues;
      std::vector<dealii::Vector<double>> eigenvectors; // full space, if asked
      unsigned int                        n_negative = 0;
    };

    /**
     * Static equilibrium of the shell under a uniform overpressure
     * P_inf = P_st (1 + eps) with the polytropic gas core (model.md §4-6).
     * The equilibrium is the stationary point of the potential
     *   Pi(q) = E_int(q) + P_inf V(q) + P_G0 V0^gamma V^(1-gamma)/(gamma-1),
     * whose gradient is the virtual-work residual with f = (P_G - P_inf) n.
     * Rigid translation (a null vector of the Jacobian) is removed by the
     * linear constraint l.q = l.q_ref (area-weighted mean z fixed), imposed
     * with a Lagrange multiplier.
     */
    class StaticProblem
    {
    public:
      StaticProblem(const shell::ShellModel &model,
                    const double             P_st,
                    const double             P_G0,
                    const double             gamma);

      const shell::ShellModel &
      model() const
      {
        return shell_model;
      }
      unsigned int
      n_dofs() const
      {
        return shell_model.n_dofs();
      }
      double
      far_field_pressure(const double eps) const
      {
        return P_st * (1. + eps);
      }
      double
      gas_pressure(const double V) const;
      double
      V0() const
      {
        return shell_model.reference_volume();
      }

      /// Residual R = dPi/dq; Jacobian dR/dq and dR/deps if not null.
      void
      residual(const dealii::Vector<double> &q,
               const double                  eps,
               dealii::Vector<double>       &R,
               dealii::FullMatrix<double>   *J,
               dealii::Vector<double>       *R_eps) const;

      /// The translation constraint l.q = c.
      const dealii::Vector<double> &
      constraint() const
      {
        return ell;
      }
      double
      constraint_value() const
      {
        return ell_value;
      }

      /**
       * The Jacobian bordered by the translation constraint,
       * [J l; l^T 0], and, if R_eps is given, also by the load derivative
       * and a last row (the arclength equation):
       * [J l R_eps; l^T 0 0; last_row^T 0 corner].
       */
      dealii::LAPACKFullMatrix<double>
      bordered_jacobian(const dealii::FullMatrix<double> &J,
                        const dealii::Vector<double>     *R_eps    = nullptr,
                        const dealii::Vector<double>     *last_row = nullptr,
                        const double                      corner   = 0.) const;

      /**
       * A Newton update of (q, ...) whose first n_dofs() entries change the
       * shell, scaled in place so that no piece of the shell passes
       * through another along it (ShellModel::admissible_step; nothing to
       * do without a contact barrier).
       */
      void
      scale_to_admissible(const dealii::Vector<double> &q,
                          dealii::Vector<double>       &update) const;

      /**
       * Newton at fixed eps (with the constraint). q is the initial guess and
       * the result. Returns the number of iterations, or -1 if it did not
       * converge (q is then left at the initial guess).
       */
      int
      solve(dealii::Vector<double> &q,
            const double            eps,
            const NewtonSettings   &settings) const;

      /**
       * Generalized eigenvalues J v = mu M v on the constraint subspace,
       * M the reference L^2 Gram matrix: the stability of an equilibrium
       * (stable if all mu > 0) with eigenvalues that converge under
       * refinement.
       */
      Stability
      stability(const dealii::FullMatrix<double> &J,
                const bool                        want_vectors,
                const bool all_eigenvalues = false) const;

      /// The reference L^2 Gram matrix (also the continuation metric).
      const dealii::FullMatrix<double> &
      gram() const
      {
        return gram_matrix;
      }

    private:
      const shell::ShellModel   &shell_model;
      double                     P_st;
      double                     P_G0;
      double                     gamma;
      dealii::Vector<double>     ell;
      double                     ell_value;
      dealii::FullMatrix<double> gram_matrix;
      /// W = Z L^{-T}: Z an orthonormal basis of ker(l^T), Z^T M Z = L L^T;
      /// W^T J W has the eigenvalues of the generalized problem.
      dealii::FullMatrix<double> W;
    };
  } // namespace statics
} // namespace mbshell

#endif
