#include <Sacado.hpp>

#include <mbshell/core/exceptions.h>
#include <mbshell/shell/contact_barrier.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    namespace
    {
      template <typename Number>
      Number
      barrier(const Number &d, const double gap)
      {
        using std::log;
        const Number s = d - gap;
        return -s * s * log(d / gap);
      }

      /// The distance from P to the segment AB; y = (P, A, B) as
      /// (x, z) pairs.
      template <typename Number>
      Number
      point_segment_distance(const Number y[6])
      {
        using std::sqrt;
        const Number ex = y[4] - y[2], ez = y[5] - y[3];
        const Number px = y[0] - y[2], pz = y[1] - y[3];
        Number       t = (px * ex + pz * ez) / (ex * ex + ez * ez);
        // Beyond an end the nearest point is that end (t constant there).
        if (t < 0.)
          t = 0.;
        else if (t > 1.)
          t = 1.;
        const Number dx = px - t * ex, dz = pz - t * ez;
        return sqrt(dx * dx + dz * dz);
      }

    } // namespace

    double
    contact_barrier_value(const double d, const double gap)
    {
      return d < gap ? barrier(d, gap) : 0.;
    }

    ContactBarrier::ContactBarrier(const BSplineCurve   &curve,
                                   const Vector<double> &q_ref,
                                   const double          gap,
                                   const double          stiffness,
                                   const unsigned int    samples_per_element,
                                   const double          exclusion)
      : n_dofs(curve.n_dofs())
      , d_hat(gap)
      , kappa(stiffness)
    {
      AssertThrow(gap > 0. && stiffness > 0. && samples_per_element > 0,
                  ExcMessage("contact barrier: the gap, the stiffness and the "
                             "samples per element must be positive"));
      // The meridian's vertices P_0..P_M (linear in q), then the mirror
      // images of P_{M-1}..P_1: the closed polygon through the axis.
      const unsigned int M = samples_per_element * curve.n_elements();
      for (unsigned int k = 0; k <= M; ++k)
        {
          unsigned int e;
          double       t;
          curve.locate(double(k) / M, e, t);
          double N[4], dN[4], d2N[4];
          BSplineCurve::basis(t, curve.element_length(), N, dN, d2N);
          const auto map = curve.local_map(e);
          Vertex     v;
          for (unsigned int a = 0; a < 4; ++a)
            {
              if (map[a].sign != 0. && N[a] != 0.)
                v.x_terms.emplace_back(map[a].index, map[a].sign * N[a]);
              if (map[4 + a].sign != 0. && N[a] != 0.)
                v.z_terms.emplace_back(map[4 + a].index,
                                       map[4 + a].sign * N[a]);
            }
          vertices.push_back(std::move(v));
        }
      for (unsigned int k = M - 1; k >= 1; --k)
        {
          Vertex mirror = vertices[k];
          for (auto &term : mirror.x_terms)
            term.second = -term.second;
          vertices.push_back(std::move(mirror));
        }
      const unsigned int n = vertices.size(); // 2 M

      // Reference arclength along the closed polygon.
      const auto          p0 = positions(q_ref);
      std::vector<double> s(n + 1, 0.), length(n);
      for (unsigned int v = 0; v < n; ++v)
        {
          const auto &a = p0[v], &b = p0[(v + 1) % n];
          length[v] = std::hypot(b.x - a.x, b.z - a.z);
          s[v + 1]  = s[v] + length[v];
        }
      const double L         = s[n];
      const auto   separated = [&](const unsigned int u, const unsigned int v) {
        const double ds = std::abs(s[u] - s[v]);
        return std::min(ds, L - ds) >= exclusion * gap;
      };
      for (unsigned int k = 0; k <= M; ++k)
        {
          const double l_k = 0.5 * (length[k] + length[(k + n - 1) % n]);
          for (unsigned int m = 0; m < n; ++m)
            {
              const unsigned int m1 = (m + 1) % n;
              if (m == k || m1 == k || !separated(k, m) || !separated(k, m1))
                continue;
              pairs.push_back({k, m, kappa * l_k * length[m] / gap});
            }
        }
    }

    std::vector<ContactBarrier::Position>
    ContactBarrier::positions(const Vector<double> &q) const
    {
      AssertThrow(q.size() == n_dofs,
                  ExcMessage("contact barrier: wrong number of dofs"));
      std::vector<Position> p(vertices.size());
      for (unsigned int v = 0; v < vertices.size(); ++v)
        {
          double x = 0., z = 0.;
          for (const auto &[i, w] : vertices[v].x_terms)
            x += w * q[i];
          for (const auto &[i, w] : vertices[v].z_terms)
            z += w * q[i];
          p[v] = {x, z};
        }
      return p;
    }

    double
    ContactBarrier::distance(const std::vector<Position> &p,
                             const Pair                  &pair) const
    {
      const auto &P = p[pair.point], &A = p[pair.segment],
                 &B     = p[(pair.segment + 1) % p.size()];
      const double y[6] = {P.x, P.z, A.x, A.z, B.x, B.z};
      return point_segment_distance(y);
    }

    bool
    ContactBarrier::near(const std::vector<Position> &p, const Pair &pair) const
    {
      const auto &P = p[pair.point], &A = p[pair.segment],
                 &B = p[(pair.segment + 1) % p.size()];
      return P.x > std::min(A.x, B.x) - d_hat &&
             P.x < std::max(A.x, B.x) + d_hat &&
             P.z > std::min(A.z, B.z) - d_hat &&
             P.z < std::max(A.z, B.z) + d_hat;
    }

    double
    ContactBarrier::energy(const Vector<double> &q) const
    {
      const auto p = positions(q);
      double     E = 0.;
      for (const auto &pair : pairs)
        if (near(p, pair))
          {
            const double d = distance(p, pair);
            if (!(d > 0.))
              return std::numeric_limits<double>::infinity();
            E += pair.weight * contact_barrier_value(d, d_hat);
          }
      return E;
    }

    void
    ContactBarrier::add_derivatives(const Vector<double> &q,
                                    Vector<double>       &R,
                                    FullMatrix<double>   *J) const
    {
      using Inner  = Sacado::Fad::SFad<double, 6>;
      using AD     = Sacado::Fad::SFad<Inner, 6>;
      const auto p = positions(q);
      for (const auto &pair : pairs)
        {
          if (!near(p, pair))
            continue;
          const unsigned int v[3] = {pair.point,
                                     pair.segment,
                                     static_cast<unsigned int>(
                                       (pair.segment + 1) % p.size())};
          double             y0[6];
          for (unsigned int a = 0; a < 3; ++a)
            {
              y0[2 * a]     = p[v[a]].x;
              y0[2 * a + 1] = p[v[a]].z;
            }
          const double d0 = point_segment_distance(y0);
          if (!(d0 < d_hat))
            continue;
          AssertThrow(d0 > 0.,
                      ExcMessage("contact barrier: two pieces of the shell "
                                 "touch (distance 0)"));
          AD y[6];
          for (unsigned int c = 0; c < 6; ++c)
            y[c] = AD(6, c, Inner(6, c, y0[c]));
          const AD b = barrier(point_segment_distance(y), d_hat);
          // The coordinates' terms in q: c = 2 a + (0: x, 1: z).
          const auto terms = [&](const unsigned int c)
            -> const std::vector<std::pair<unsigned int, double>> & {
            return c % 2 == 0 ? vertices[v[c / 2]].x_terms :
                                vertices[v[c / 2]].z_terms;
          };
          for (unsigned int c = 0; c < 6; ++c)
            {
              const double g = pair.weight * b.dx(c).val();
              for (const auto &[i, w] : terms(c))
                R[i] += g * w;
              if (!J)
                continue;
              for (unsigned int c2 = 0; c2 < 6; ++c2)
                {
                  const double H = pair.weight * b.dx(c).dx(c2);
                  if (H == 0.)
                    continue;
                  for (const auto &[i, w] : terms(c))
                    for (const auto &[j, w2] : terms(c2))
                      (*J)(i, j) += H * w * w2;
                }
            }
        }
    }

    double
    ContactBarrier::min_distance(const Vector<double> &q) const
    {
      const auto p = positions(q);
      double     d = std::numeric_limits<double>::infinity();
      for (const auto &pair : pairs)
        d = std::min(d, distance(p, pair));
      return d;
    }

    unsigned int
    ContactBarrier::active_pairs(const Vector<double> &q) const
    {
      const auto   p = positions(q);
      unsigned int n = 0;
      for (const auto &pair : pairs)
        n += near(p, pair) && distance(p, pair) < d_hat;
      return n;
    }

    double
    ContactBarrier::step_bound(const Vector<double> &q,
                               const Vector<double> &dq,
                               const double          fraction) const
    {
      const auto p = positions(q), dp = positions(dq);
      double     alpha = 1.;
      for (const auto &pair : pairs)
        {
          const unsigned int b      = (pair.segment + 1) % p.size();
          const double       d0     = distance(p, pair);
          const auto         motion = [&](const unsigned int v) {
            return std::hypot(dp[v].x, dp[v].z);
          };
          const double reach =
            motion(pair.point) + std::max(motion(pair.segment), motion(b));
          const double allowed = d0 - fraction * std::min(d0, d_hat);
          if (reach > allowed)
            alpha = std::min(alpha, allowed / reach);
        }
      return alpha;
    }
  } // namespace shell
} // namespace mbshell
