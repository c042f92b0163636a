// Mesh motion: (1) a P4 deformation of the interface of amplitude 0.3 R0
// keeps every cell valid (min det(dx/dX) reported); (2) a translation by
// 5 R0 with the whole mesh following rigidly keeps every cell exactly as it
// was and the enclosed volume unchanged; (3) a steady state stays steady on
// a moving, deforming mesh: the bubble translates at U = 0.5 with the
// liquid moving with it (u = U e_z, p = P_inf is exact) while the outer
// sphere stays fixed, so the mesh is compressed in front and stretched
// behind. (4) With a following motion that is affine in its coefficients,
// the mesh built from the precomputed column extensions equals the one
// built by interpolating the boundary data (Laplace update, Winslow
// correction) to round-off. (5) A step whose mesh cannot follow the
// boundary (here a motion that refuses a window of times) is rejected and
// shortened like a failed Newton iteration, so the run goes on past the
// window; a boundary that no step can reach stops the run with the
// mesh's diagnosis.

#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/flow/laplace_motion.h>
#include <mbshell/flow/winslow_motion.h>
#include <mbshell/time/prescribed_flow.h>

#include <boost/math/special_functions/legendre.hpp>

#include <cmath>
#include <fstream>

#include <mbshell/flow/vector_helpers.h>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  /// Normal displacement a P_n(cos theta) e_r, growing linearly to t = 1.
  class ShapeMode : public flow::PrescribedMotion
  {
  public:
    ShapeMode(const unsigned int n, const double a)
      : n(n)
      , a(a)
    {
    }
    Tensor<1, 2>
    displacement(const Point<2> &X, const double t) const override
    {
      const double r = X.norm();
      return std::min(t, 1.) * a * boost::math::legendre_p(n, X[1] / r) * X / r;
    }

  private:
    const unsigned int n;
    const double       a;
  };

  /// The P4 mode, except that no mesh follows it for t in (t_a, t_b).
  class RefusedWindow : public ShapeMode
  {
  public:
    RefusedWindow(const double t_a, const double t_b)
      : ShapeMode(4, 0.3)
      , t_a(t_a)
      , t_b(t_b)
    {
    }
    Tensor<1, 2>
    displacement(const Point<2> &X, const double t) const override
    {
      if (t > t_a && t < t_b)
        throw SolverFailure("mesh motion: refused at t = " + std::to_string(t));
      return ShapeMode::displacement(X, t);
    }

  private:
    const double t_a, t_b;
  };

  /// Rigid translation by U t; the outer sphere follows or stays.
  class Translation : public flow::PrescribedMotion
  {
  public:
    Translation(const double U, const bool mesh_follows)
      : U(U)
      , follows(mesh_follows)
    {
    }
    Tensor<1, 2>
    displacement(const Point<2> &, const double t) const override
    {
      Tensor<1, 2> d;
      d[1] = U * t;
      return d;
    }
    double
    shift(const double t) const override
    {
      return follows ? U * t : 0.;
    }

  private:
    const double U;
    const bool   follows;
  };

  class UniformStream : public Function<2>
  {
  public:
    UniformStream(const double U)
      : Function<2>(3)
      , U(U)
    {
    }
    double
    value(const Point<2> &, const unsigned int c) const override
    {
      return c == 1 ? U : 0.;
    }

  private:
    const double U;
  };

  /// Y0 P2 + Y1 P3 in the normal direction plus Y2 e_z; the outer sphere
  /// follows by sin(Y2) (any function of Y). Declared affine or not.
  class ModeSum : public flow::SolutionFollowingMotion
  {
  public:
    explicit ModeSum(const bool declared_affine)
      : declared_affine(declared_affine)
    {
    }
    Tensor<1, 2>
    displacement(const Vector<double> &Y, const Point<2> &X) const override
    {
      const double c = X[1] / X.norm();
      Tensor<1, 2> d = (Y[0] * boost::math::legendre_p(2, c) +
                        Y[1] * boost::math::legendre_p(3, c)) *
                       X / X.norm();
      d[1] += Y[2];
      return d;
    }
    double
    shift(const Vector<double> &Y) const override
    {
      return std::sin(Y[2]);
    }
    bool
    affine() const override
    {
      return declared_affine;
    }

  private:
    const bool declared_affine;
  };

  /// max |a - b| of two displacements.
  double
  max_difference(const TrilinosWrappers::MPI::Vector &a,
                 const TrilinosWrappers::MPI::Vector &b)
  {
    TrilinosWrappers::MPI::Vector diff(a.locally_owned_elements(),
                                       MPI_COMM_WORLD);
    flow::add_owned(1., a, diff);
    flow::add_owned(-1., b, diff);
    return diff.linfty_norm();
  }

  flow::ExteriorMeshParameters
  mesh_parameters()
  {
    return polar_mesh(10., 0.05, 1.2, 16, 0);
  }

} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Cell quality to 1e-6; the rigid and steady-state errors are
  // round-off, compared to 1e-11 absolute.
  std::ofstream              out = golden_output(1e-6, 1e-11);
  const flow::FlowParameters fp;
  const auto                 P_inf = [](double) { return 0.; };

  {
    const ShapeMode      p4(4, 0.3);
    time::PrescribedFlow s_run(
      mesh_parameters(), fp, fixed_steps(0.25), p4, P_inf, MPI_COMM_WORLD);
    time::FlowIntegrator &s         = *s_run.solver;
    double                min_ratio = 1.;
    s.run(1., [&](const time::StepReport &r) {
      min_ratio = std::min(min_ratio, r.min_jacobian_ratio);
    });
    std::cout << "P4, amplitude 0.3: min det(dx/dX) = " << min_ratio
              << std::endl;
    out << "P4 amplitude 0.3: min det(dx/dX) = " << min_ratio << std::endl;
    out << "P4 amplitude 0.3: all cells valid (min det > 0.2): "
        << (min_ratio > 0.2) << std::endl;
    MBSHELL_CHECK(min_ratio > 0.2, "min det " << min_ratio);
  }
  {
    const Translation    move(5., true);
    time::PrescribedFlow s_run(
      mesh_parameters(), fp, fixed_steps(0.25), move, P_inf, MPI_COMM_WORLD);
    time::FlowIntegrator &s = *s_run.solver;
    double       min_ratio = 1., max_ratio_error = 0., volume_error = 0.;
    const double V0 = s.mesh_motion().enclosed_volume();
    s.run(1., [&](const time::StepReport &r) {
      min_ratio = std::min(min_ratio, r.min_jacobian_ratio);
      max_ratio_error =
        std::max(max_ratio_error, std::abs(r.min_jacobian_ratio - 1.));
      volume_error = std::max(volume_error, std::abs(r.volume / V0 - 1.));
    });
    std::cout << "translation by 5: |min det - 1| = " << max_ratio_error
              << ", volume relative change = " << volume_error << std::endl;
    out << "translation by 5 R0: max |min det - 1| = " << max_ratio_error
        << ", max |V/V0 - 1| = " << volume_error << std::endl;
    out << "translation by 5 R0: cells unchanged and volume kept (1e-9): "
        << (max_ratio_error < 1e-9 && volume_error < 1e-9) << std::endl;
    MBSHELL_CHECK(max_ratio_error < 1e-9 && volume_error < 1e-9, "rigid");
  }
  {
    const double         U = 0.5;
    const Translation    move(U, false);
    time::PrescribedFlow s_run(
      mesh_parameters(), fp, fixed_steps(0.1), move, P_inf, MPI_COMM_WORLD);
    time::FlowIntegrator &s = *s_run.solver;
    s.set_initial_velocity(UniformStream(U));
    double min_ratio = 1.;
    s.run(2., [&](const time::StepReport &r) {
      min_ratio = std::min(min_ratio, r.min_jacobian_ratio);
    });
    const auto e =
      flow::flow_errors(s.navier_stokes(), s.solution(), UniformStream(U));
    std::cout << "steady stream on a deforming mesh (min det " << min_ratio
              << "): velocity error " << e.velocity_L2 << ", pressure error "
              << e.pressure_L2 << std::endl;
    out << "deforming mesh: min det = " << min_ratio
        << ", velocity L2 error = " << e.velocity_L2
        << ", pressure L2 error = " << e.pressure_L2 << std::endl;
    out << "steady state kept on a deforming mesh (1e-10): "
        << (e.velocity_L2 < 1e-10 && e.pressure_L2 < 1e-10 && min_ratio < 0.95)
        << std::endl;
    MBSHELL_CHECK(e.velocity_L2 < 1e-10 && e.pressure_L2 < 1e-10,
                  "steady state drifts");
  }
  {
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    flow::make_exterior_mesh(tria, mesh_parameters());
    const ModeSum        affine(true), general(false);
    const Vector<double> Y0({0.2, -0.1, 0.3}), Y1({0.21, -0.09, 0.31});
    double               laplace_difference = 0., winslow_difference = 0.;
    flow::LaplaceMotion  by_columns(tria), by_interpolation(tria);
    by_columns.follow(affine, 3);
    by_interpolation.follow(general, 3);
    by_columns.update(Y1);
    by_interpolation.update(Y1);
    laplace_difference = max_difference(by_columns.displacement(),
                                        by_interpolation.displacement());
    flow::WinslowMotion w_columns(tria), w_interpolation(tria);
    w_columns.follow(affine, 3);
    w_interpolation.follow(general, 3);
    w_columns.update(Y0);
    w_interpolation.update(Y0);
    w_columns.correct(Y1);
    w_interpolation.correct(Y1);
    winslow_difference =
      max_difference(w_columns.displacement(), w_interpolation.displacement());
    // The correction moved the mesh (it is not a no-op).
    flow::WinslowMotion w_start(tria);
    w_start.follow(general, 3);
    w_start.update(Y0);
    const double moved =
      max_difference(w_columns.displacement(), w_start.displacement());
    std::cout << "affine following motion: laplace " << laplace_difference
              << ", winslow correction " << winslow_difference << " (moved "
              << moved << ")" << std::endl;
    out << "affine following motion: columns against interpolation: "
           "laplace update and winslow correction agree (1e-12), the "
           "correction moved the mesh (> 1e-3): "
        << (laplace_difference < 1e-12 && winslow_difference < 1e-12 &&
            moved > 1e-3)
        << std::endl;
    MBSHELL_CHECK(laplace_difference < 1e-12 && winslow_difference < 1e-12,
                  "column extensions differ: " << laplace_difference << ", "
                                               << winslow_difference);
    MBSHELL_CHECK(moved > 1e-3, "correction did not move the mesh");
  }
  {
    // Steps of 0.25 land at 0.75 in the window (0.7, 0.8): that step is
    // halved, the next one passes.
    const RefusedWindow  window(0.7, 0.8);
    time::PrescribedFlow s_run(
      mesh_parameters(), fp, fixed_steps(0.25), window, P_inf, MPI_COMM_WORLD);
    unsigned int rejections = 0;
    s_run.solver->run(1., [&](const time::StepReport &r) {
      rejections += r.rejections;
    });
    const bool reached_end = std::abs(s_run.solver->time() - 1.) < 1e-12;
    std::cout << "refused window: reached t = " << s_run.solver->time()
              << " with " << rejections << " rejected step(s)" << std::endl;
    out << "a step whose mesh fails is rejected and shortened, the run "
           "goes on: "
        << (reached_end && rejections == 1) << std::endl;
    MBSHELL_CHECK(reached_end && rejections == 1,
                  "t = " << s_run.solver->time() << ", " << rejections
                         << " rejections");
    // Refused from 0.7 on: the steps shrink to the minimum, the mesh's
    // reason is the diagnosis.
    const RefusedWindow  forever(0.7, 10.);
    time::PrescribedFlow stop_run(
      mesh_parameters(), fp, fixed_steps(0.25), forever, P_inf, MPI_COMM_WORLD);
    std::string diagnosis;
    try
      {
        stop_run.solver->run(1., [](const time::StepReport &) {});
      }
    catch (const SolverFailure &e)
      {
        diagnosis = e.what();
      }
    const bool named =
      diagnosis.find("mesh motion: refused") != std::string::npos &&
      stop_run.solver->time() > 0.69 && stop_run.solver->time() < 0.7;
    std::cout << "refused from 0.7: stopped at t = " << stop_run.solver->time()
              << ": " << diagnosis << std::endl;
    out << "a boundary no step reaches stops the run just before it, with "
           "the mesh's diagnosis: "
        << named << std::endl;
    MBSHELL_CHECK(named,
                  "stopped at " << stop_run.solver->time() << ": "
                                << diagnosis);
  }
}
