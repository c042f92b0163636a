#include <Sacado.hpp>
#include <deal.II/base/numbers.h>
#include <deal.II/base/quadrature_lib.h>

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
      // Second-order forward AD with sizes fixed at compile time (an element
      // has 8 dofs): Sacado's SFad needs no heap memory, where the dynamic
      // types behind Differentiation::AD spend a third of a static study in
      // malloc/free (measured with perf, doc/benchmarks.md).
      using Inner    = Sacado::Fad::SFad<double, 8>;
      using ADNumber = Sacado::Fad::SFad<Inner, 8>;

      /// Gradient and Hessian of an element functional by Sacado, scattered
      /// into global storage with the signs of the pole reflection; the
      /// gradient alone with first-order AD (about 8x cheaper) if no
      /// Hessian is wanted. f(e, c) is generic in the number type.
      template <typename Functional>
      void
      assemble_functional(const BSplineCurve   &curve,
                          const Vector<double> &q,
                          const Functional     &f,
                          Vector<double>       &gradient,
                          FullMatrix<double>   *hessian)
      {
        gradient.reinit(curve.n_dofs());
        if (hessian)
          hessian->reinit(curve.n_dofs(), curve.n_dofs());
        for (unsigned int e = 0; e < curve.n_elements(); ++e)
          {
            const auto map = curve.local_map(e);
            const auto c   = curve.gather(q, e);
            if (!hessian)
              {
                std::array<Inner, 8> ca;
                for (unsigned int i = 0; i < 8; ++i)
                  ca[i] = Inner(8, i, c[i]);
                const Inner F = f(e, ca);
                for (unsigned int i = 0; i < 8; ++i)
                  if (map[i].sign != 0.)
                    gradient[map[i].index] += map[i].sign * F.dx(i);
                continue;
              }
            std::array<ADNumber, 8> ca;
            for (unsigned int i = 0; i < 8; ++i)
              ca[i] = ADNumber(8, i, Inner(8, i, c[i]));
            const ADNumber F = f(e, ca);
            for (unsigned int i = 0; i < 8; ++i)
              {
                if (map[i].sign == 0.)
                  continue;
                gradient[map[i].index] += map[i].sign * F.dx(i).val();
                for (unsigned int j = 0; j < 8; ++j)
                  if (map[j].sign != 0.)
                    (*hessian)(map[i].index, map[j].index) +=
                      map[i].sign * map[j].sign * F.dx(i).dx(j);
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
    Number
    ShellModel::element_energy(const unsigned int           e,
                               const std::array<Number, 8> &c) const
    {
      Number energy = 0.;
      for (const ReferencePoint &r : ref_points[e])
        {
          const auto p =
            BSplineCurve::evaluate_local(c, r.t, spline.element_length());
          const Kinematics<Number> k = compute_kinematics(p, r);
          const Number W = membrane_energy(mat, k.lambda_s, k.lambda_p) +
                           bending_energy(mat, k.K_s, k.K_p) +
                           mat.inv_We * k.lambda_s * k.lambda_p;
          energy = energy + W * (2. * numbers::PI * r.x0 * r.s0 * r.weight);
        }
      return energy;
    }

    template <typename Number>
    Number
    ShellModel::element_volume(const unsigned int           e,
                               const std::array<Number, 8> &c) const
    {
      Number V = 0.;
      for (const ReferencePoint &r : ref_points[e])
        {
          const auto p =
            BSplineCurve::evaluate_local(c, r.t, spline.element_length());
          V = V - numbers::PI * p.x * p.x * p.z_xi * r.weight;
        }
      return V;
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

    double
    ShellModel::internal_energy(const Vector<double> &q) const
    {
      double E = 0.;
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        E += element_energy<double>(e, spline.gather(q, e));
      return E;
    }

    void
    ShellModel::internal_residual(const Vector<double> &q,
                                  Vector<double>       &R,
                                  FullMatrix<double>   *J) const
    {
      assemble_functional(
        spline,
        q,
        [this](const unsigned int e, const auto &c) {
          using Number = typename std::decay_t<decltype(c)>::value_type;
          return element_energy<Number>(e, c);
        },
        R,
        J);
    }

    double
    ShellModel::volume(const Vector<double> &q) const
    {
      double V = 0.;
      for (unsigned int e = 0; e < spline.n_elements(); ++e)
        V += element_volume<double>(e, spline.gather(q, e));
      return V;
    }

    void
    ShellModel::volume_derivatives(const Vector<double> &q,
                                   Vector<double>       &dV,
                                   FullMatrix<double>   *d2V) const
    {
      assemble_functional(
        spline,
        q,
        [this](const unsigned int e, const auto &c) {
          using Number = typename std::decay_t<decltype(c)>::value_type;
          return element_volume<Number>(e, c);
        },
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
      return compute_kinematics(p, make_reference_point(p0, t, 0.));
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
