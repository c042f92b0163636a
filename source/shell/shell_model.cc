#include <Sacado.hpp>
#include <deal.II/base/numbers.h>
#include <deal.II/base/quadrature_lib.h>

#include <mbshell/shell/contact_barrier.h>
#include <mbshell/shell/shell_model.h>

#include <cmath>
#include <type_traits>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    namespace
    {
      // The integrands depend on the dofs only through the curve point
      // p = (x, x', x'', z, z', z'') of CurvePoint, which is linear in the 8
      // element dofs: p = B c. So AD runs over the entries of p that an
      // integrand uses, at each quadrature point, and the element gradient
      // and Hessian are B^T g and B^T H B. Sacado's SFad needs no heap
      // memory, where the dynamic types behind Differentiation::AD spent a
      // third of a static study in malloc/free; AD over p instead of the 8
      // dofs halved the Hessian (doc/benchmarks.md).

      /// Indices into (x, x', x'', z, z', z'') of the entries an integrand
      /// depends on: the energy not on z (translation), the volume only on
      /// x and z'.
      constexpr std::array<unsigned int, 5> energy_entries = {{0, 1, 2, 4, 5}};
      constexpr std::array<unsigned int, 2> volume_entries = {{0, 4}};

      template <unsigned int n>
      using FirstOrder = Sacado::Fad::SFad<double, n>;
      template <unsigned int n>
      using SecondOrder = Sacado::Fad::SFad<FirstOrder<n>, n>;

      /// The entries of p in the order of CurvePoint.
      template <typename Number>
      std::array<Number *, 6>
      entries(CurvePoint<Number> &p)
      {
        return {{&p.x, &p.x_xi, &p.x_xixi, &p.z, &p.z_xi, &p.z_xixi}};
      }

      /// p in AD numbers, the used entries seeded as the independent
      /// variables (first or second order), the others constant.
      template <typename Number, std::size_t n>
      CurvePoint<Number>
      seeded(CurvePoint<double> p, const std::array<unsigned int, n> &used)
      {
        CurvePoint<Number> pa;
        const auto         values = entries(p);
        const auto         seeds  = entries(pa);
        for (unsigned int k = 0; k < 6; ++k)
          *seeds[k] = *values[k];
        for (unsigned int k = 0; k < n; ++k)
          {
            const double v = *values[used[k]];
            if constexpr (std::is_same_v<Number, SecondOrder<n>>)
              *seeds[used[k]] = Number(n, k, FirstOrder<n>(n, k, v));
            else
              *seeds[used[k]] = Number(n, k, v);
          }
        return pa;
      }

      /**
       * Gradient and Hessian of a functional sum_e sum_r f(r, p(r)) over the
       * quadrature points r of the elements, scattered into global storage
       * with the signs of the pole reflection; the gradient alone with
       * first-order AD if no Hessian is wanted. f(r, p) is generic in the
       * number type and depends only on the entries `used` of p.
       */
      template <std::size_t n, typename PointFunctional>
      void
      assemble_functional(
        const BSplineCurve                             &curve,
        const std::vector<std::vector<ReferencePoint>> &points,
        const Vector<double>                           &q,
        const std::array<unsigned int, n>              &used,
        const PointFunctional                          &f,
        Vector<double>                                 &gradient,
        FullMatrix<double>                             *hessian)
      {
        gradient.reinit(curve.n_dofs());
        if (hessian)
          hessian->reinit(curve.n_dofs(), curve.n_dofs());
        const double h = curve.element_length();
        for (unsigned int e = 0; e < curve.n_elements(); ++e)
          {
            const auto c         = curve.gather(q, e);
            double     g_e[8]    = {};
            double     H_e[8][8] = {};
            for (const ReferencePoint &r : points[e])
              {
                double D[3][4];
                BSplineCurve::basis(r.t, h, D[0], D[1], D[2]);
                // Row k of dp/dc: entry used[k] = 3 comp + derivative d of p
                // depends on the dofs 4 comp + a with the weights D[d][a].
                double B[n][8] = {};
                for (unsigned int k = 0; k < n; ++k)
                  for (unsigned int a = 0; a < 4; ++a)
                    B[k][4 * (used[k] / 3) + a] = D[used[k] % 3][a];
                const auto p =
                  BSplineCurve::evaluate_local(c, D[0], D[1], D[2]);
                double g[n];
                double H[n][n];
                if (hessian)
                  {
                    const auto F = f(r, seeded<SecondOrder<n>>(p, used));
                    for (unsigned int k = 0; k < n; ++k)
                      {
                        g[k] = F.dx(k).val();
                        for (unsigned int l = 0; l < n; ++l)
                          H[k][l] = F.dx(k).dx(l);
                      }
                  }
                else
                  {
                    const auto F = f(r, seeded<FirstOrder<n>>(p, used));
                    for (unsigned int k = 0; k < n; ++k)
                      g[k] = F.dx(k);
                  }
                for (unsigned int k = 0; k < n; ++k)
                  for (unsigned int i = 0; i < 8; ++i)
                    g_e[i] += g[k] * B[k][i];
                if (!hessian)
                  continue;
                // H_e += B^T H B, in fixed-size loops the compiler vectorises.
                for (unsigned int k = 0; k < n; ++k)
                  {
                    double HB_k[8] = {};
                    for (unsigned int l = 0; l < n; ++l)
                      for (unsigned int j = 0; j < 8; ++j)
                        HB_k[j] += H[k][l] * B[l][j];
                    for (unsigned int i = 0; i < 8; ++i)
                      for (unsigned int j = 0; j < 8; ++j)
                        H_e[i][j] += B[k][i] * HB_k[j];
                  }
              }
            const auto map = curve.local_map(e);
            for (unsigned int i = 0; i < 8; ++i)
              {
                if (map[i].sign == 0.)
                  continue;
                gradient[map[i].index] += map[i].sign * g_e[i];
                if (hessian)
                  for (unsigned int j = 0; j < 8; ++j)
                    if (map[j].sign != 0.)
                      (*hessian)(map[i].index, map[j].index) +=
                        map[i].sign * map[j].sign * H_e[i][j];
              }
          }
      }

      /// Reference geometry of the point p0 of the stress-free curve.
      ReferencePoint
      make_reference_point(const CurvePoint<double> &p0,
                           const double              t,
                           const double              weight)
      {
        const double   s = std::hypot(p0.x_xi, p0.z_xi);
        ReferencePoint r;
        r.t      = t;
        r.weight = weight;
        r.x0     = p0.x;
        r.s0     = s;
        r.k_s0   = (p0.z_xi * p0.x_xixi - p0.x_xi * p0.z_xixi) / (s * s * s);
        r.k_p0   = -p0.z_xi / (s * p0.x);
        return r;
      }
    } // namespace

    ShellModel::ShellModel(const BSplineCurve   &curve,
                           const ShellMaterial  &material,
                           const Vector<double> &reference,
                           const unsigned int    n_quadrature_points)
      : spline(curve)
      , mat(material)
      , q_ref(reference)
      , ref_points(curve.n_elements())
    {
      AssertThrow(reference.size() == curve.n_dofs(),
                  ExcMessage("reference shape has the wrong number of dofs"));
      const QGauss<1> gauss(n_quadrature_points);
      const double    h = curve.element_length();
      for (unsigned int e = 0; e < curve.n_elements(); ++e)
        {
          const auto c = curve.gather(reference, e);
          for (unsigned int iq = 0; iq < gauss.size(); ++iq)
            {
              const double t = gauss.point(iq)[0];
              const auto   p = BSplineCurve::evaluate_local(c, t, h);
              AssertThrow(p.x > 0. && std::hypot(p.x_xi, p.z_xi) > 0.,
                          ExcMessage("reference shape crosses the axis or "
                                     "is degenerate at element " +
                                     std::to_string(e)));
              ref_points[e].push_back(
                make_reference_point(p, t, gauss.weight(iq) * h));
            }
        }
      V_ref = volume(reference);
      A_ref = area(reference);
    }

    template <typename Number>
    std::array<Number, 3>
    ShellModel::point_energy_parts(const ReferencePoint     &r,
                                   const CurvePoint<Number> &p) const
    {
      const Kinematics<Number> k = compute_kinematics(p, r, mat.bending);
      const Number             area_ratio = k.lambda_s * k.lambda_p;
      const double             dA0 = 2. * numbers::PI * r.x0 * r.s0 * r.weight;
      return {
        {membrane_energy(mat.membrane, mat.G, k.lambda_s, k.lambda_p) * dA0,
         bending_energy(
           mat.bending, mat.K_B, k.lambda_s, k.lambda_p, k.K_s, k.K_p) *
           dA0,
         mat.inv_We * area_ratio * dA0}};
    }

    template <typename Number>
    Number
    ShellModel::point_energy(const ReferencePoint     &r,
                             const CurvePoint<Number> &p) const
    {
      const auto parts = point_energy_parts(r, p);
      return parts[0] + parts[1] + parts[2];
    }

    template <typename Number>
    Number
    ShellModel::point_volume(const ReferencePoint     &r,
                             const CurvePoint<Number> &p) const
    {
      return -numbers::PI * p.x * p.x * p.z_xi * r.weight;
    }

    template <typename PointFunctional>
    double
    ShellModel::integrate(const dealii::Vector<double> &q,
                          const PointFunctional        &f) const
    {
      double sum = 0.;
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        {
          const auto c = spline.gather(q, e);
          for (const ReferencePoint &r : ref_points[e])
            sum +=
              f(r,
                BSplineCurve::evaluate_local(c, r.t, spline.element_length()));
        }
      return sum;
    }

    template <typename Number>
    Number
    ShellModel::element_dissipation(const unsigned int           e,
                                    const std::array<Number, 8> &c,
                                    const std::array<Number, 8> &cdot) const
    {
      using std::sqrt;
      Number     Phi = 0.;
      const auto h   = spline.element_length();
      for (const ReferencePoint &r : ref_points[e])
        {
          const auto   p  = BSplineCurve::evaluate_local(c, r.t, h);
          const auto   pd = BSplineCurve::evaluate_local(cdot, r.t, h);
          const Number s2 = p.x_xi * p.x_xi + p.z_xi * p.z_xi;
          // Rates of stretch lambda'/lambda.
          const Number rate_s = (p.x_xi * pd.x_xi + p.z_xi * pd.z_xi) / s2;
          const Number rate_p = pd.x / p.x;
          // Per current area: D lambda_s lambda_p per reference area.
          const Number area_ratio = sqrt(s2) / r.s0 * p.x / r.x0;
          Phi = Phi + viscous_dissipation(mat, rate_s, rate_p) * area_ratio *
                        (2. * numbers::PI * r.x0 * r.s0 * r.weight);
        }
      return Phi;
    }

    void
    ShellModel::viscous_residual(const Vector<double> &q,
                                 const Vector<double> &qdot,
                                 Vector<double>       &R,
                                 FullMatrix<double>   *J_q,
                                 FullMatrix<double>   *J_qdot) const
    {
      const unsigned int n = n_dofs();
      R.reinit(n);
      if (J_q)
        J_q->reinit(n, n);
      if (J_qdot)
        J_qdot->reinit(n, n);
      if (mat.inv_Re_s == 0. && mat.inv_Re_sh == 0.)
        return;
      if (!J_q && !J_qdot)
        {
          // The residual alone: first derivatives with respect to the
          // rates (a Newton iteration on a kept Jacobian, the energy
          // budget).
          using Rate = Sacado::Fad::SFad<double, 8>;
          for (unsigned int e = 0; e < spline.n_elements(); ++e)
            {
              const auto          map = spline.local_map(e);
              const auto          c   = spline.gather(q, e);
              const auto          cd  = spline.gather(qdot, e);
              std::array<Rate, 8> ca, cda;
              for (unsigned int i = 0; i < 8; ++i)
                {
                  ca[i]  = Rate(c[i]);
                  cda[i] = Rate(8, i, cd[i]);
                }
              const Rate Phi = element_dissipation<Rate>(e, ca, cda);
              for (unsigned int i = 0; i < 8; ++i)
                if (map[i].sign != 0.)
                  R[map[i].index] += map[i].sign * Phi.dx(i);
            }
          return;
        }
      // Outer derivatives with respect to the rates give R; the inner ones,
      // with respect to (c, cdot), give both Jacobians.
      using InnerRate = Sacado::Fad::SFad<double, 16>;
      using RateAD    = Sacado::Fad::SFad<InnerRate, 8>;
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        {
          const auto            map = spline.local_map(e);
          const auto            c   = spline.gather(q, e);
          const auto            cd  = spline.gather(qdot, e);
          std::array<RateAD, 8> ca, cda;
          for (unsigned int i = 0; i < 8; ++i)
            {
              ca[i]  = RateAD(InnerRate(16, i, c[i]));
              cda[i] = RateAD(8, i, InnerRate(16, 8 + i, cd[i]));
            }
          const RateAD Phi = element_dissipation<RateAD>(e, ca, cda);
          for (unsigned int i = 0; i < 8; ++i)
            {
              if (map[i].sign == 0.)
                continue;
              const InnerRate &Ri = Phi.dx(i);
              R[map[i].index] += map[i].sign * Ri.val();
              for (unsigned int j = 0; j < 8; ++j)
                {
                  if (map[j].sign == 0.)
                    continue;
                  const double s = map[i].sign * map[j].sign;
                  if (J_q)
                    (*J_q)(map[i].index, map[j].index) += s * Ri.dx(j);
                  if (J_qdot)
                    (*J_qdot)(map[i].index, map[j].index) += s * Ri.dx(8 + j);
                }
            }
        }
    }

    void
    ShellModel::set_contact(std::shared_ptr<const ContactBarrier> contact)
    {
      barrier = std::move(contact);
    }

    double
    ShellModel::admissible_step(const Vector<double> &q,
                                const Vector<double> &dq) const
    {
      return barrier ? barrier->step_bound(q, dq, 0.1) : 1.;
    }

    double
    ShellModel::internal_energy(const Vector<double> &q) const
    {
      return integrate(q,
                       [this](const auto &r, const auto &p) {
                         return point_energy(r, p);
                       }) +
             (barrier ? barrier->energy(q) : 0.);
    }

    StoredEnergy
    ShellModel::stored_energy(const Vector<double> &q) const
    {
      // One pass over the quadrature points, the parts summed beside it.
      std::array<double, 3> parts{};
      integrate(q, [&](const auto &r, const auto &p) {
        const auto e = point_energy_parts(r, p);
        for (unsigned int i = 0; i < 3; ++i)
          parts[i] += e[i];
        return 0.;
      });
      return {parts[0], parts[1], parts[2], barrier ? barrier->energy(q) : 0.};
    }

    void
    ShellModel::internal_residual(const Vector<double> &q,
                                  Vector<double>       &R,
                                  FullMatrix<double>   *J) const
    {
      assemble_functional(
        spline,
        ref_points,
        q,
        energy_entries,
        [this](const auto &r, const auto &p) { return point_energy(r, p); },
        R,
        J);
      if (barrier)
        barrier->add_derivatives(q, R, J);
    }

    double
    ShellModel::volume(const Vector<double> &q) const
    {
      return integrate(q, [this](const auto &r, const auto &p) {
        return point_volume(r, p);
      });
    }

    void
    ShellModel::volume_derivatives(const Vector<double> &q,
                                   Vector<double>       &dV,
                                   FullMatrix<double>   *d2V) const
    {
      assemble_functional(
        spline,
        ref_points,
        q,
        volume_entries,
        [this](const auto &r, const auto &p) { return point_volume(r, p); },
        dV,
        d2V);
    }

    double
    ShellModel::area(const Vector<double> &q) const
    {
      double A = 0.;
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        {
          const auto c = spline.gather(q, e);
          for (const ReferencePoint &r : ref_points[e])
            {
              const auto p =
                BSplineCurve::evaluate_local(c, r.t, spline.element_length());
              A +=
                2. * numbers::PI * p.x * std::hypot(p.x_xi, p.z_xi) * r.weight;
            }
        }
      return A;
    }

    double
    ShellModel::centroid_z(const Vector<double> &q) const
    {
      double V = 0., Vz = 0.;
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        {
          const auto c = spline.gather(q, e);
          for (const ReferencePoint &r : ref_points[e])
            {
              const auto p =
                BSplineCurve::evaluate_local(c, r.t, spline.element_length());
              const double dV = -numbers::PI * p.x * p.x * p.z_xi * r.weight;
              V += dV;
              Vz += p.z * dV;
            }
        }
      return Vz / V;
    }

    Kinematics<double>
    ShellModel::kinematics(const Vector<double> &q, const double xi) const
    {
      unsigned int e;
      double       t;
      spline.locate(xi, e, t);
      const auto p  = BSplineCurve::evaluate_local(spline.gather(q, e),
                                                  t,
                                                  spline.element_length());
      const auto p0 = BSplineCurve::evaluate_local(spline.gather(q_ref, e),
                                                   t,
                                                   spline.element_length());
      return compute_kinematics(p,
                                make_reference_point(p0, t, 0.),
                                mat.bending);
    }

    FullMatrix<double>
    ShellModel::gram_matrix() const
    {
      FullMatrix<double> M(n_dofs(), n_dofs());
      const double       h = spline.element_length();
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        {
          const auto map = spline.local_map(e);
          for (const ReferencePoint &r : ref_points[e])
            {
              double N[4], dN[4], d2N[4];
              BSplineCurve::basis(r.t, h, N, dN, d2N);
              const double dA0 = 2. * numbers::PI * r.x0 * r.s0 * r.weight;
              for (unsigned int comp = 0; comp < 2; ++comp)
                for (unsigned int a = 0; a < 4; ++a)
                  for (unsigned int b = 0; b < 4; ++b)
                    {
                      const auto &ma = map[4 * comp + a];
                      const auto &mb = map[4 * comp + b];
                      if (ma.sign != 0. && mb.sign != 0.)
                        M(ma.index, mb.index) +=
                          ma.sign * mb.sign * N[a] * N[b] * dA0;
                    }
            }
        }
      return M;
    }

    Vector<double>
    ShellModel::mean_z_functional() const
    {
      Vector<double> l(n_dofs());
      const double   h = spline.element_length();
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        {
          const auto map = spline.local_map(e);
          for (const ReferencePoint &r : ref_points[e])
            {
              double N[4], dN[4], d2N[4];
              BSplineCurve::basis(r.t, h, N, dN, d2N);
              const double dA0 = 2. * numbers::PI * r.x0 * r.s0 * r.weight;
              for (unsigned int a = 0; a < 4; ++a)
                l[map[4 + a].index] += map[4 + a].sign * N[a] * dA0;
            }
        }
      l /= A_ref;
      return l;
    }
  } // namespace shell
} // namespace mbshell
