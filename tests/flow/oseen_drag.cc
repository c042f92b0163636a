// Drag at Re_d = 2 U R / nu = 1 (Re = 0.5 in units of R and U = 1): a fixed
// sphere, the uniform stream imposed where it enters the outer sphere
// (R_inf = 100, traction where it leaves), steady state by large BDF steps.
// Compared with Oseen's 6 pi mu U R (1 + 3 Re_d/16) and Proudman & Pearson's
// 6 pi mu U R (1 + 3 Re_d/16 + 9/160 Re_d^2 ln(Re_d/2)). Oseen's correction is
// the first term of an asymptotic expansion and over-predicts the drag at
// Re_d = 1 (the numerical literature, e.g. Dennis & Walker 1971, gives a
// ratio to Stokes of about 1.15): the test asserts the computed drag lies
// above Stokes, below Oseen and within 2 % of Proudman & Pearson.

#include <deal.II/base/mpi.h>

#include <mbshell/flow/analytic_solutions.h>

#include <cmath>
#include <fstream>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  class UniformStream : public Function<2>
  {
  public:
    UniformStream()
      : Function<2>(3)
    {
    }
    double
    value(const Point<2> &, const unsigned int c) const override
    {
      return c == 1 ? 1. : 0.;
    }
  };
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The drag ratio to 1e-5 (10 times below its distance to Proudman-
  // Pearson); F_P/F likewise.
  std::ofstream        out  = golden_output(1e-5, 1e-12);
  const auto           mesh = polar_mesh(100., 0.05, 1.15, 16, 0);
  flow::FlowParameters fp;
  fp.Re              = 0.5;
  const double  Re_d = 2. * fp.Re;
  UniformStream stream;
  const auto    F = forces_on_fixed_sphere(
    mesh, fp, 1e3, stream, true, flow::StokesFlowPastSphere(1., fp.Re), 1e4);
  const double stokes  = 6. * M_PI / fp.Re;
  const double ratio   = (F.F_P + F.F_V) / stokes;
  const double oseen   = 1. + 3. * Re_d / 16.;
  const double pearson = oseen + 9. / 160. * Re_d * Re_d * std::log(Re_d / 2.);
  std::cout << "F / (6 pi mu U R) = " << ratio << " (Oseen " << oseen
            << ", Proudman-Pearson " << pearson
            << "), F_P/F = " << F.F_P / (F.F_P + F.F_V) << std::endl;
  const bool ok =
    ratio > 1.05 && ratio < oseen && std::abs(ratio / pearson - 1.) < 0.02;
  out << "F / (6 pi mu U R) = " << ratio << ", Oseen " << oseen
      << ", Proudman-Pearson " << pearson
      << ", F_P / F = " << F.F_P / (F.F_P + F.F_V) << std::endl;
  out << "above Stokes, below Oseen, within 2 % of Proudman-Pearson: " << ok
      << std::endl;
  MBSHELL_CHECK(ok, "drag ratio " << ratio);
}
