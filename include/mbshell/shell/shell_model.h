#ifndef mbshell_shell_shell_model_h
#define mbshell_shell_shell_model_h

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <mbshell/shell/bspline_curve.h>
#include <mbshell/shell/constitutive_laws.h>

#include <array>
#include <memory>
#include <vector>

namespace mbshell
{
  namespace shell
  {
    class ContactBarrier;

    /// Reference (stress-free) geometry at one quadrature point.
    struct ReferencePoint
    {
      double t;      // local element coordinate
      double weight; // quadrature weight times element length (d xi)
      double x0;     // distance from the axis
      double s0;     // arclength metric |dX0/dxi|
      double k_s0;   // meridional curvature
      double k_p0;   // azimuthal curvature
    };

    /// Kinematics at a point of the current curve relative to the reference.
    template <typename Number>
    struct Kinematics
    {
      Number lambda_s, lambda_p; // stretches
      Number K_s, K_p;           // bending strains of the bending law
    };

    /// The stored energy of the shell by its parts (model.md §3, all with
    /// the factor 2 pi): membrane, bending, surface tension A/We and the
    /// contact barrier.
    struct StoredEnergy
    {
      double membrane = 0., bending = 0., surface = 0., contact = 0.;
      double
      total() const
      {
        return membrane + bending + surface + contact;
      }
    };

    /**
     * The B-spline shell: kinematics, the internal virtual work of the
     * membrane, bending and surface-tension laws (model.md §3-4) with its
     * exact Jacobian, and the geometric functionals (volume, area, centroid)
     * with their derivatives.
     *
     * The elastic part of the virtual work is the first variation of the
     * stored energy (membrane + bending + A/We), so residual and Jacobian
     * are the gradient and Hessian of the energy, computed with Sacado at
     * each quadrature point with respect to the curve point there. The
     * load (gas pressure, liquid traction) is not part of this class: the
     * static solver adds a uniform pressure through the volume derivatives,
     * the dynamic solver will add the liquid traction.
     *
     * All integrals include the factor 2 pi of the surface of revolution.
     */
    class ShellModel
    {
    public:
      ShellModel(const BSplineCurve           &curve,
                 const ShellMaterial          &material,
                 const dealii::Vector<double> &reference,
                 const unsigned int            n_quadrature_points = 5);

      const BSplineCurve &
      curve() const
      {
        return spline;
      }
      const ShellMaterial &
      material() const
      {
        return mat;
      }
      const dealii::Vector<double> &
      reference() const
      {
        return q_ref;
      }
      unsigned int
      n_dofs() const
      {
        return spline.n_dofs();
      }

      /// Self-contact as part of the stored energy (nullptr, the default:
      /// none; the shell may then pass through itself, and the solvers stop
      /// at a crossing).
      void
      set_contact(std::shared_ptr<const ContactBarrier> contact);
      /// The contact barrier, nullptr if none.
      const ContactBarrier *
      contact() const
      {
        return barrier.get();
      }
      /**
       * The largest fraction in [0, 1] of the step dq from q along which no
       * piece of the shell can pass through another (ContactBarrier::
       * step_bound, no pair closer than a tenth of its distance or of the
       * gap); 1 without a barrier. Newton iterations scale their updates
       * by it.
       */
      double
      admissible_step(const dealii::Vector<double> &q,
                      const dealii::Vector<double> &dq) const;

      /// Stored energy: membrane + bending + A/We (+ contact).
      double
      internal_energy(const dealii::Vector<double> &q) const;

      /// The same energy by its parts.
      StoredEnergy
      stored_energy(const dealii::Vector<double> &q) const;

      /**
       * Internal virtual work residual R_i = dE/dq_i and, if J is not null,
       * its exact Jacobian dR_i/dq_j (both overwritten).
       */
      void
      internal_residual(const dealii::Vector<double> &q,
                        dealii::Vector<double>       &R,
                        dealii::FullMatrix<double>   *J) const;

      /**
       * Viscous membrane virtual work (model.md §3) at the shape q moving
       * with velocity qdot: R_i = dPhi/dqdot_i, Phi the dissipation
       * potential integrated over the reference surface (the viscous
       * tensions are its derivatives with respect to the stretch rates).
       * If J_q / J_qdot are not null they receive dR/dq and dR/dqdot.
       * All outputs are overwritten; a shell without viscosity gives zeros.
       */
      void
      viscous_residual(const dealii::Vector<double> &q,
                       const dealii::Vector<double> &qdot,
                       dealii::Vector<double>       &R,
                       dealii::FullMatrix<double>   *J_q,
                       dealii::FullMatrix<double>   *J_qdot) const;

      /// Enclosed volume V = pi int x^2 (-z_xi) dxi.
      double
      volume(const dealii::Vector<double> &q) const;

      /// dV/dq (overwritten) and, if d2V is not null, the Hessian.
      void
      volume_derivatives(const dealii::Vector<double> &q,
                         dealii::Vector<double>       &dV,
                         dealii::FullMatrix<double>   *d2V) const;

      double
      area(const dealii::Vector<double> &q) const;

      /// z of the volume centroid.
      double
      centroid_z(const dealii::Vector<double> &q) const;

      /// Stretches and bending strains at xi.
      Kinematics<double>
      kinematics(const dealii::Vector<double> &q, const double xi) const;

      /**
       * L^2 Gram matrix of the displacement basis on the reference surface,
       * M_ij = int phi_i . phi_j dA0: the metric of the stability problem.
       */
      dealii::FullMatrix<double>
      gram_matrix() const;

      /**
       * The linear functional l with l.q = area-weighted mean of z over the
       * reference surface: the constraint that removes rigid translation.
       */
      dealii::Vector<double>
      mean_z_functional() const;

      double
      reference_volume() const
      {
        return V_ref;
      }
      double
      reference_area() const
      {
        return A_ref;
      }

      /// Reference geometry at the quadrature points of element e.
      const std::vector<ReferencePoint> &
      reference_points(const unsigned int e) const
      {
        return ref_points[e];
      }

    private:
      /// The membrane, bending and surface-tension energies at a quadrature
      /// point, times its area element.
      template <typename Number>
      std::array<Number, 3>
      point_energy_parts(const ReferencePoint     &r,
                         const CurvePoint<Number> &p) const;

      /// Their sum.
      template <typename Number>
      Number
      point_energy(const ReferencePoint &r, const CurvePoint<Number> &p) const;

      /// The enclosed volume's integrand at a quadrature point.
      template <typename Number>
      Number
      point_volume(const ReferencePoint &r, const CurvePoint<Number> &p) const;

      /// Sum of f(r, p) over all quadrature points of the curve q.
      template <typename PointFunctional>
      double
      integrate(const dealii::Vector<double> &q,
                const PointFunctional        &f) const;

      template <typename Number>
      Number
      element_dissipation(const unsigned int           e,
                          const std::array<Number, 8> &c,
                          const std::array<Number, 8> &cdot) const;

      BSplineCurve                             spline;
      ShellMaterial                            mat;
      dealii::Vector<double>                   q_ref;
      std::vector<std::vector<ReferencePoint>> ref_points;
      double                                   V_ref;
      double                                   A_ref;
      std::shared_ptr<const ContactBarrier>    barrier;
    };

    /// Kinematics at a quadrature point, for any number type: the
    /// stretches and the bending strains of the law.
    template <typename Number>
    Kinematics<Number>
    compute_kinematics(const CurvePoint<Number> &p,
                       const ReferencePoint     &r,
                       const BendingLaw         &bending)
    {
      using std::sqrt;
      const Number        s = sqrt(p.x_xi * p.x_xi + p.z_xi * p.z_xi);
      Deformation<Number> d;
      d.lambda_s = s / r.s0;
      d.lambda_p = p.x / r.x0;
      // lambda_s k_s and lambda_p k_p written so that no 1/x appears.
      d.lk_s = (p.z_xi * p.x_xixi - p.x_xi * p.z_xixi) / (s * s * r.s0);
      d.lk_p = -p.z_xi / (s * r.x0);
      d.k_s0 = r.k_s0;
      d.k_p0 = r.k_p0;
      const auto         K = bending_strains(bending, d);
      Kinematics<Number> k;
      k.lambda_s = d.lambda_s;
      k.lambda_p = d.lambda_p;
      k.K_s      = K[0];
      k.K_p      = K[1];
      return k;
    }
  } // namespace shell
} // namespace mbshell

#endif
