// Stokes drag: a fixed no-slip sphere in the stream U e_z at Re = 1e-3, the
// exact Stokes solution imposed on the outer sphere (so that the truncation
// does not enter): the viscous force 4 pi mu U R and the pressure force
// 2 pi mu U R within 1 % (they come from the weak residual and the pressure
// integral, doc/flow.md).

#include <deal.II/base/mpi.h>

#include <mbshell/flow/analytic_solutions.h>

#include <cmath>
#include <fstream>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The force ratios to 1e-6: a 1e-4 drift of the drag fails.
  std::ofstream        out  = golden_output(1e-6, 1e-12);
  const auto           mesh = polar_mesh(10., 0.05, 1.2, 16, 0);
  flow::FlowParameters fp;
  fp.Re                        = 1e-3;
  const double               U = 1.;
  flow::StokesFlowPastSphere exact(U, fp.Re);
  const auto F = forces_on_fixed_sphere(mesh, fp, 1., exact, false, exact, 3.);
  const double mu = 1. / fp.Re;
  const double eV = F.F_V / (4. * M_PI * mu * U) - 1.;
  const double eP = F.F_P / (2. * M_PI * mu * U) - 1.;
  std::cout << "F_V / (4 pi mu U R) - 1 = " << eV
            << ", F_P / (2 pi mu U R) - 1 = " << eP << std::endl;
  out << "F_V / (4 pi mu U R) = " << F.F_V / (4. * M_PI * mu * U)
      << ", F_P / (2 pi mu U R) = " << F.F_P / (2. * M_PI * mu * U)
      << std::endl;
  out << "F_V and F_P within 1 % of Stokes: "
      << (std::abs(eV) < 0.01 && std::abs(eP) < 0.01) << std::endl;
  MBSHELL_CHECK(std::abs(eV) < 0.01 && std::abs(eP) < 0.01, "drag");
}
