// The exact (Sacado) Jacobian of the static residual, gas law included,
// against central finite differences of the residual on a perfect sphere,
// a dimpled shape and a strongly deformed (buckled-like) shape.

#include <mbshell/shell/law_parameters.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/static_scene.h>

#include <cmath>
#include <fstream>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

double
fd_error(const statics::StaticProblem &problem,
         const Vector<double>         &q,
         const double                  eps)
{
  Vector<double>     R, Rp, Rm;
  FullMatrix<double> J;
  problem.residual(q, eps, R, &J, nullptr);
  const double h     = 1e-6;
  double       err   = 0.;
  double       scale = 0.;
  for (unsigned int j = 0; j < q.size(); ++j)
    {
      Vector<double> qp(q), qm(q);
      qp[j] += h;
      qm[j] -= h;
      problem.residual(qp, eps, Rp, nullptr, nullptr);
      problem.residual(qm, eps, Rm, nullptr, nullptr);
      for (unsigned int i = 0; i < q.size(); ++i)
        {
          const double fd = (Rp[i] - Rm[i]) / (2. * h);
          err             = std::max(err, std::abs(fd - J(i, j)));
          scale           = std::max(scale, std::abs(J(i, j)));
        }
    }
  return err / scale;
}

/// Central differences of the viscous residual in q and in qdot.
double
viscous_fd_error(const shell::ShellModel &model,
                 const Vector<double>    &q,
                 const Vector<double>    &qdot)
{
  Vector<double>     R, Rp, Rm;
  FullMatrix<double> Jq, Jv;
  model.viscous_residual(q, qdot, R, &Jq, &Jv);
  const double h   = 1e-6;
  double       err = 0., scale = 0.;
  for (const bool rate : {false, true})
    for (unsigned int j = 0; j < q.size(); ++j)
      {
        Vector<double> qp(q), qm(q), vp(qdot), vm(qdot);
        (rate ? vp : qp)[j] += h;
        (rate ? vm : qm)[j] -= h;
        model.viscous_residual(qp, vp, Rp, nullptr, nullptr);
        model.viscous_residual(qm, vm, Rm, nullptr, nullptr);
        const FullMatrix<double> &J = rate ? Jv : Jq;
        for (unsigned int i = 0; i < q.size(); ++i)
          {
            err = std::max(err, std::abs((Rp[i] - Rm[i]) / (2. * h) - J(i, j)));
            scale = std::max(scale, std::abs(J(i, j)));
          }
      }
  return err / scale;
}

int
main()
{
  // FD errors are truncation and round-off: compared to 1e-8 absolute,
  // so that a Jacobian error of 1e-8 relative or more fails.
  std::ofstream             out = golden_output(1e-3, 1e-8);
  const PhysicalParameters  phys;
  const Scales              scales(phys);
  const shell::BSplineCurve curve(16);

  shell::ReferenceShapeParameters dimple;
  dimple.location = shell::ReferenceShapeParameters::Location::north;

  // A strongly deformed state: the sphere compressed by 20 % with a P4
  // indentation of amplitude 0.15 and a P3 tilt of the poles.
  Vector<double> deformed = curve.interpolate(
    [](const double xi) {
      const double th = M_PI * xi, c = std::cos(th);
      const double P4 = (35 * std::pow(c, 4) - 30 * c * c + 3) / 8.;
      return 0.8 * (1. - 0.15 * P4) * std::sin(th);
    },
    [](const double xi) {
      const double th = M_PI * xi, c = std::cos(th);
      const double P4 = (35 * std::pow(c, 4) - 30 * c * c + 3) / 8.;
      const double P3 = (5 * c * c * c - 3 * c) / 2.;
      return 0.8 * (1. - 0.15 * P4 + 0.05 * P3) * c;
    });

  const shell::ShellLaws     mooney_rivlin{shell::MooneyRivlin()};
  const statics::StaticScene sphere(curve,
                                    scales,
                                    mooney_rivlin,
                                    shell::ReferenceShapeParameters());
  const statics::StaticScene dimpled(curve, scales, mooney_rivlin, dimple);
  Vector<double>             compressed(sphere.shape.q);
  compressed *= 0.9;

  const double e1 = fd_error(sphere.problem, compressed, 1.0);
  const double e2 = fd_error(dimpled.problem, dimpled.shape.q, 0.5);
  const double e3 = fd_error(sphere.problem, deformed, 1.5);
  // Viscous membrane: a deformed shape moving with a non-uniform velocity,
  // and the uniform dilation of the sphere, whose viscous virtual work along
  // q_ref is 8 pi R tau_v with tau_v = (2/Re_s) R'/R, i.e. 16 pi R'/Re_s.
  Vector<double> velocity(deformed);
  velocity.add(-1., sphere.shape.q);
  velocity *= 3.;
  const double   e4 = viscous_fd_error(sphere.model, deformed, velocity);
  Vector<double> Rv, rate(sphere.shape.q);
  rate *= 0.7; // R' = 0.7 at R = 0.9
  sphere.model.viscous_residual(compressed, rate, Rv, nullptr, nullptr);
  const double dilation = std::abs(
    (Rv * sphere.shape.q) / (16. * M_PI * 0.7 * sphere.material.inv_Re_s) - 1.);
  out << "viscous membrane: FD error = " << e4
      << ", sphere dilation error = " << dilation << std::endl;
  out << "viscous membrane: FD error below 1e-6: " << (e4 < 1e-6)
      << ", sphere dilation within 1e-5: " << (dilation < 1e-5) << std::endl;
  std::cout << "viscous " << e4 << " dilation " << dilation << std::endl;
  MBSHELL_CHECK(e4 < 1e-6 && dilation < 1e-5, "viscous membrane");

  out << "relative FD errors: " << e1 << ", " << e2 << ", " << e3 << std::endl;
  out << "relative FD error below 1e-6:" << std::endl
      << "  perfect sphere (compressed): " << (e1 < 1e-6) << std::endl
      << "  dimpled shape:               " << (e2 < 1e-6) << std::endl
      << "  strongly deformed shape:     " << (e3 < 1e-6) << std::endl;
  std::cout << e1 << " " << e2 << " " << e3 << std::endl;
  MBSHELL_CHECK(e1 < 1e-6 && e2 < 1e-6 && e3 < 1e-6, "Jacobian mismatch");

  // The bending strain k - k0 (a reading of doc/readings.md) on the
  // strongly deformed shape, whose curvature differs from the reference's.
  shell::QuadraticBending curvature_only;
  curvature_only.stretched_curvature = false;
  const statics::StaticScene k_minus_k0(curve,
                                        scales,
                                        {shell::MooneyRivlin(), curvature_only},
                                        shell::ReferenceShapeParameters());
  const double               e5 = fd_error(k_minus_k0.problem, deformed, 1.5);
  out << "bending strain k - k0, strongly deformed shape: relative FD error "
         "below 1e-6: "
      << (e5 < 1e-6) << std::endl;
  std::cout << "k - k0 " << e5 << std::endl;
  MBSHELL_CHECK(e5 < 1e-6, "Jacobian mismatch with k - k0");

  // The other membrane laws, differentiated automatically like
  // Mooney-Rivlin, on the strongly deformed shape.
  shell::Hookean hookean;
  hookean.nu_m = 0.8;
  shell::Skalak skalak;
  skalak.C = 10.;
  for (const shell::MembraneLaw &law :
       {shell::MembraneLaw(hookean), shell::MembraneLaw(skalak)})
    {
      const statics::StaticScene scene(curve,
                                       scales,
                                       {law},
                                       shell::ReferenceShapeParameters());
      const double               e = fd_error(scene.problem, deformed, 1.5);
      out << shell::law_name(law)
          << " membrane, strongly deformed shape: relative FD error below "
             "1e-6: "
          << (e < 1e-6) << std::endl;
      std::cout << shell::law_name(law) << " " << e << std::endl;
      MBSHELL_CHECK(e < 1e-6,
                    "Jacobian mismatch with " << shell::law_name(law));
    }
}
