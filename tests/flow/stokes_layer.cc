// Stokes layer: a sphere oscillating along the axis, z_c = A (1 - cos t),
// U = A sin t, A = 0.01, at Re = 200 (Stokes layer delta = sqrt(2/Re) = 0.1),
// the whole mesh following it rigidly. The force of the liquid in the third
// period, fitted as -(a U + b dU/dt), against the unsteady Stokes result
// (Stokes 1851; Landau & Lifshitz §24), with mu = 1/Re, rho = omega = R = 1:
//   a = 6 pi mu (1 + R/delta),  b = 3 pi R^2 sqrt(2 mu) (1 + 2R/(9 delta))
// (b holds the added mass 2 pi/3 and the Basset part), within 1 %; and the
// fit changes by less than 0.5 % when the radial grading is refined.

#include <deal.II/base/mpi.h>
#include <deal.II/lac/full_matrix.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/prescribed_flow.h>

#include <cmath>
#include <fstream>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  constexpr double A = 0.01;

  class Oscillation : public flow::PrescribedMotion
  {
  public:
    Tensor<1, 2>
    displacement(const Point<2> &, const double t) const override
    {
      Tensor<1, 2> d;
      d[1] = shift(t);
      return d;
    }
    double
    shift(const double t) const override
    {
      return A * (1. - std::cos(t));
    }
  };

  /// Least-squares (a, b) of F = -(a U + b U') over the third period.
  std::array<double, 2>
  fitted_force(const double first_cell, const double growth)
  {
    const auto           mesh = polar_mesh(15., first_cell, growth, 16, 0);
    flow::FlowParameters fp;
    fp.Re                      = 200.;
    fp.far_field               = flow::FarFieldCondition::traction;
    const time::StepControl sc = fixed_steps(2. * M_PI / 100.);
    const Oscillation       motion;
    time::PrescribedFlow    solver_run(
      mesh, fp, sc, motion, [](double) { return 0.; }, MPI_COMM_WORLD);
    time::FlowIntegrator &solver = *solver_run.solver;
    FullMatrix<double>    N(2, 2);
    Vector<double>        rhs(2);
    solver.run(6. * M_PI, [&](const time::StepReport &r) {
      if (r.t < 4. * M_PI - 1e-9)
        return;
      const auto   F        = flow::interface_integrals(solver.navier_stokes(),
                                               solver.last_step_data(),
                                               solver.solution());
      const double basis[2] = {-A * std::sin(r.t), -A * std::cos(r.t)};
      for (unsigned int i = 0; i < 2; ++i)
        {
          rhs[i] += basis[i] * (F.F_P + F.F_V);
          for (unsigned int j = 0; j < 2; ++j)
            N(i, j) += basis[i] * basis[j];
        }
    });
    N.gauss_jordan();
    Vector<double> ab(2);
    N.vmult(ab, rhs);
    return {{ab[0], ab[1]}};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The fitted force coefficients to 1e-5 (their error to the exact
  // unsteady Stokes force is some 1e-3).
  std::ofstream out = golden_output(1e-5, 1e-12);
  const double  mu = 1. / 200., delta = std::sqrt(2. * mu);
  const double  a_exact = 6. * M_PI * mu * (1. + 1. / delta);
  const double  b_exact =
    3. * M_PI * std::sqrt(2. * mu) * (1. + 2. / (9. * delta));
  const auto coarse = fitted_force(0.02, 1.2);
  const auto fine   = fitted_force(0.01, 1.1);
  std::cout << "a: exact " << a_exact << ", coarse " << coarse[0] << ", fine "
            << fine[0] << std::endl
            << "b: exact " << b_exact << ", coarse " << coarse[1] << ", fine "
            << fine[1] << std::endl;
  const double ea = std::abs(fine[0] / a_exact - 1.),
               eb = std::abs(fine[1] / b_exact - 1.);
  const double ca = std::abs(fine[0] / coarse[0] - 1.),
               cb = std::abs(fine[1] / coarse[1] - 1.);
  std::cout << "relative errors " << ea << " " << eb << ", grading change "
            << ca << " " << cb << std::endl;
  out << "a: exact " << a_exact << ", coarse " << coarse[0] << ", fine "
      << fine[0] << std::endl
      << "b: exact " << b_exact << ", coarse " << coarse[1] << ", fine "
      << fine[1] << std::endl;
  out << "force within 1 % of unsteady Stokes: " << (ea < 0.01 && eb < 0.01)
      << std::endl
      << "grading refinement changes it by < 0.5 %: "
      << (ca < 5e-3 && cb < 5e-3) << std::endl;
  MBSHELL_CHECK(ea < 0.01 && eb < 0.01, "Stokes force");
  MBSHELL_CHECK(ca < 5e-3 && cb < 5e-3, "grading");
}
