#ifndef mbshell_shell_contact_barrier_h
#define mbshell_shell_contact_barrier_h

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <mbshell/shell/bspline_curve.h>

#include <utility>
#include <vector>

namespace mbshell
{
  namespace shell
  {
    /// The log barrier of incremental potential contact (Li et al. 2020),
    /// b(d) = -(d - gap)^2 log(d / gap) for 0 < d < gap and 0 beyond: C2 at
    /// d = gap, unbounded as d -> 0.
    double
    contact_barrier_value(const double d, const double gap);

    /**
     * Self-contact of the shell as an energy of its shape q.
     *
     * The surface of revolution is closed through its axis: the meridian
     * and its mirror image (-x, z) form one closed curve. Sampled at a
     * number of points per element (points linear in q), it is a closed
     * polygon with 2 M segments, M = samples x elements. The energy is
     *
     *   E_c = (kappa / gap) sum_k sum_m l_k l_m b(d(P_k, segment m)),
     *
     * over the meridian's vertices P_k (k = 0..M, poles included) and the
     * segments m of the closed polygon that are farther from P_k along the
     * reference curve than the exclusion length, l_k the reference length
     * vertex k carries, l_m that of segment m and d the point-segment
     * distance: a quadrature of kappa / gap times the double integral of
     * the barrier over the meridian, so that its force does not grow with
     * the number of segments within the gap. It stays unbounded when a
     * point reaches a segment. One sum holds the
     * three ways the surface can touch itself: the north pole against the
     * south (segments at the south pole), the meridian against itself, and
     * the meridian against its mirror image (a crossing of the axis). Each
     * vertex carries a barrier, the poles too; a weight 2 pi x would vanish
     * there (doc/contact.md).
     *
     * The pairs are fixed by the reference curve, so E_c is a fixed sum of
     * C2 barriers of point-segment distances (C1 in q, piecewise C2). The
     * broad phase skips a pair whose segment's bounding box lies farther
     * than the gap from its point. Gradient and Hessian are exact (Sacado
     * over the six coordinates of a pair, then the chain rule through the
     * linear map to q).
     */
    class ContactBarrier
    {
    public:
      /// gap: d_hat (units of R0); stiffness: kappa (a pressure: a
      /// dimensionless energy per length^3); exclusion: the pairs closer along
      /// the reference curve than exclusion x gap are left out (besides a
      /// point's own two segments).
      ContactBarrier(const BSplineCurve           &curve,
                     const dealii::Vector<double> &q_ref,
                     const double                  gap,
                     const double                  stiffness,
                     const unsigned int            samples_per_element = 4,
                     const double                  exclusion           = 4.);

      double
      gap() const
      {
        return d_hat;
      }

      /// E_c(q).
      double
      energy(const dealii::Vector<double> &q) const;

      /// Adds dE_c/dq to R and, if J is not null, its Hessian to J.
      void
      add_derivatives(const dealii::Vector<double> &q,
                      dealii::Vector<double>       &R,
                      dealii::FullMatrix<double>   *J) const;

      /// The smallest point-segment distance over all pairs (no cutoff).
      double
      min_distance(const dealii::Vector<double> &q) const;

      /// The number of pairs closer than the gap.
      unsigned int
      active_pairs(const dealii::Vector<double> &q) const;

      /**
       * The largest alpha in [0, 1] such that along q + a dq, a in
       * [0, alpha], no pair comes closer than fraction x min(d0, gap), d0
       * its distance at q. Conservative: a pair's distance changes by at
       * most the motion of its point plus the larger motion of its
       * segment's ends, which are linear in a. So a step bounded by it
       * cannot pass one piece of the shell through another.
       */
      double
      step_bound(const dealii::Vector<double> &q,
                 const dealii::Vector<double> &dq,
                 const double                  fraction) const;

    private:
      /// A vertex of the closed polygon: x = sum w q_i over x_terms, the
      /// same for z (the mirror's x has the signs flipped).
      struct Vertex
      {
        std::vector<std::pair<unsigned int, double>> x_terms, z_terms;
      };
      struct Position
      {
        double x, z;
      };
      struct Pair
      {
        unsigned int point, segment;
        double       weight; // kappa l_k l_m / gap
      };

      std::vector<Position>
      positions(const dealii::Vector<double> &q) const;
      /// The distance of the pair's point from its segment.
      double
      distance(const std::vector<Position> &p, const Pair &pair) const;
      /// Whether the box of the pair's segment, widened by the gap, holds
      /// its point.
      bool
      near(const std::vector<Position> &p, const Pair &pair) const;

      unsigned int        n_dofs;
      double              d_hat, kappa;
      std::vector<Vertex> vertices; // 2 M, the meridian first (0..M)
      std::vector<Pair>   pairs;
    };
  } // namespace shell
} // namespace mbshell

#endif
