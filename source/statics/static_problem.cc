#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/lapack_templates.h>

#include <mbshell/statics/static_problem.h>

#include <cmath>
#include <limits>

namespace mbshell
{
  namespace statics
  {
    using namespace dealii;

    StaticProblem::StaticProblem(const shell::ShellModel &model,
                                 const double             P_st,
                                 const double             P_G0,
                                 const double             gamma)
      : shell_model(model)
      , P_st(P_st)
      , P_G0(P_G0)
      , gamma(gamma)
      , ell(model.mean_z_functional())
      , ell_value(ell * model.reference())
      , gram_matrix(model.gram_matrix())
    {
      const unsigned int n = n_dofs();
      // Householder reflector H = I - 2 w w^T mapping u = l/|l| to +-e_k.
      Vector<double> u(ell);
      u /= u.l2_norm();
      unsigned int k = 0;
      for (unsigned int i = 0; i < n; ++i)
        if (std::abs(u[i]) > std::abs(u[k]))
          k = i;
      Vector<double> w(u);
      w[k] += (u[k] >= 0 ? 1. : -1.);
      w /= w.l2_norm();
      FullMatrix<double> Z(n, n - 1);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0, col = 0; j < n; ++j)
          if (j != k)
            Z(i, col++) = (i == j ? 1. : 0.) - 2. * w[i] * w[j];
      // B = Z^T M Z = L L^T, W = Z L^{-T}.
      FullMatrix<double> MZ(n, n - 1), B(n - 1, n - 1);
      gram_matrix.mmult(MZ, Z);
      Z.Tmmult(B, MZ);
      FullMatrix<double> L(n - 1, n - 1), L_inverse(n - 1, n - 1);
      L.cholesky(B);
      L_inverse.invert(L);
      W.reinit(n, n - 1);
      Z.mTmult(W, L_inverse);
    }

    double
    StaticProblem::gas_pressure(const double V) const
    {
      return P_G0 * std::pow(V0() / V, gamma);
    }

    void
    StaticProblem::residual(const Vector<double> &q,
                            const double          eps,
                            Vector<double>       &R,
                            FullMatrix<double>   *J,
                            Vector<double>       *R_eps) const
    {
      shell_model.internal_residual(q, R, J);
      Vector<double>     dV;
      FullMatrix<double> d2V;
      shell_model.volume_derivatives(q, dV, J ? &d2V : nullptr);
      const double V    = shell_model.volume(q);
      const double P_G  = gas_pressure(V);
      const double load = far_field_pressure(eps) - P_G;
      if (!std::isfinite(load))
        {
          // An inverted or degenerate trial shape (V <= 0 or not finite):
          // hand back a non-finite residual, which Newton and the
          // continuation corrector reject (a smaller step follows), instead
          // of tripping deal.II's finiteness checks in a Debug build.
          for (auto &r : R)
            r = std::numeric_limits<double>::quiet_NaN();
          return;
        }
      R.add(load, dV);
      if (J)
        {
          J->add(load, d2V);
          const double c = gamma * P_G / V;
          for (unsigned int i = 0; i < dV.size(); ++i)
            for (unsigned int j = 0; j < dV.size(); ++j)
              (*J)(i, j) += c * dV[i] * dV[j];
        }
      if (R_eps)
        {
          *R_eps = dV;
          *R_eps *= P_st;
        }
    }

    LAPACKFullMatrix<double>
    StaticProblem::bordered_jacobian(const FullMatrix<double> &J,
                                     const Vector<double>     *R_eps,
                                     const Vector<double>     *last_row,
                                     const double              corner) const
    {
      const unsigned int       n = n_dofs();
      const unsigned int       m = (R_eps ? n + 2 : n + 1);
      LAPACKFullMatrix<double> A(m, m);
      for (unsigned int i = 0; i < n; ++i)
        {
          for (unsigned int j = 0; j < n; ++j)
            A(i, j) = J(i, j);
          A(i, n) = A(n, i) = ell[i];
          if (R_eps)
            {
              A(i, n + 1) = (*R_eps)[i];
              A(n + 1, i) = (*last_row)[i];
            }
        }
      if (R_eps)
        A(n + 1, n + 1) = corner;
      return A;
    }

    int
    StaticProblem::solve(Vector<double>       &q,
                         const double          eps,
                         const NewtonSettings &settings) const
    {
      const unsigned int n = n_dofs();
      Vector<double>     y(n + 1), R, rhs(n + 1);
      for (unsigned int i = 0; i < n; ++i)
        y[i] = q[i];
      FullMatrix<double> J;
      Vector<double>     qi(q);
      double             previous_update = -1.;
      for (unsigned int it = 0; it <= settings.max_iterations; ++it)
        {
          for (unsigned int i = 0; i < n; ++i)
            qi[i] = y[i];
          residual(qi, eps, R, &J, nullptr);
          for (unsigned int i = 0; i < n; ++i)
            rhs[i] = -(R[i] + y[n] * ell[i]);
          rhs[n]           = -(ell * qi - ell_value);
          const double res = rhs.linfty_norm();
          if (!std::isfinite(res))
            return -1;
          LAPACKFullMatrix<double> A = bordered_jacobian(J);
          A.compute_lu_factorization();
          A.solve(rhs);
          scale_to_admissible(qi, rhs);
          y += rhs;
          const double update = rhs.linfty_norm();
          if (settings.converged(update, previous_update, res))
            {
              for (unsigned int i = 0; i < n; ++i)
                q[i] = y[i];
              return it + 1;
            }
          previous_update = update;
        }
      return -1;
    }

    void
    StaticProblem::scale_to_admissible(const Vector<double> &q,
                                       Vector<double>       &update) const
    {
      if (!shell_model.contact())
        return;
      const unsigned int n = n_dofs();
      Vector<double>     dq(n);
      for (unsigned int i = 0; i < n; ++i)
        dq[i] = update[i];
      const double alpha = shell_model.admissible_step(q, dq);
      if (alpha < 1.)
        update *= alpha;
    }

    Stability
    StaticProblem::stability(const FullMatrix<double> &J,
                             const bool                want_vectors,
                             const bool                all_eigenvalues) const
    {
      const unsigned int n = n_dofs();
      FullMatrix<double> JW(n, n - 1), C(n - 1, n - 1);
      J.mmult(JW, W);
      W.Tmmult(C, JW);
      // symmetrise against round-off
      for (unsigned int i = 0; i < n - 1; ++i)
        for (unsigned int j = 0; j < i; ++j)
          C(i, j) = C(j, i) = 0.5 * (C(i, j) + C(j, i));
      // Only the lowest eigenvalues matter (their signs and crossings): the
      // lowest few from LAPACK's dsyevr (an index range, MRRR), more while
      // they are all negative.
      const types::blas_int size = n - 1;
      Stability             s;
      for (types::blas_int wanted =
             all_eigenvalues ? size : std::min<types::blas_int>(8, size);
           ;
           wanted = std::min<types::blas_int>(2 * wanted, size))
        {
          std::vector<double> a(C.begin(), C.end()); // symmetric: no transpose
          std::vector<double> w(size), z(want_vectors ? size * wanted : 1);
          std::vector<types::blas_int> isuppz(2 * wanted);
          const types::blas_int        il = 1, iu = wanted;
          const types::blas_int        ldz = want_vectors ? size : 1;
          const double                 vl = 0., vu = 0., abstol = 0.;
          types::blas_int              found = 0, info = 0;
          double                       work_query  = 0.;
          types::blas_int              iwork_query = 0, lwork = -1, liwork = -1;
          const char                  *jobz = want_vectors ? "V" : "N";
          for (int pass = 0; pass < 2; ++pass)
            {
              std::vector<double>          work(pass ? lwork : 1);
              std::vector<types::blas_int> iwork(pass ? liwork : 1);
              syevr(jobz,
                    "I",
                    "U",
                    &size,
                    a.data(),
                    &size,
                    &vl,
                    &vu,
                    &il,
                    &iu,
                    &abstol,
                    &found,
                    w.data(),
                    z.data(),
                    &ldz,
                    isuppz.data(),
                    pass ? work.data() : &work_query,
                    &lwork,
                    pass ? iwork.data() : &iwork_query,
                    &liwork,
                    &info);
              AssertThrow(info == 0,
                          ExcMessage(
                            "stability: LAPACK dsyevr failed, info = " +
                            std::to_string(info)));
              lwork  = static_cast<types::blas_int>(work_query);
              liwork = iwork_query;
            }
          s.eigenvalues.assign(w.begin(), w.begin() + found);
          s.n_negative = 0;
          for (const double l : s.eigenvalues)
            if (l < 0.)
              ++s.n_negative;
          if (s.n_negative < s.eigenvalues.size() || wanted == size)
            {
              if (want_vectors)
                for (types::blas_int k = 0; k < found; ++k)
                  {
                    // back to the full space: v = W z_k
                    const Vector<double> z_k(z.begin() + k * size,
                                             z.begin() + (k + 1) * size);
                    Vector<double>       v(n);
                    W.vmult(v, z_k);
                    s.eigenvectors.push_back(v);
                  }
              break;
            }
        }
      return s;
    }
  } // namespace statics
} // namespace mbshell
