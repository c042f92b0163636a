// Linear breathing resonance of the Case I sphere (1 MHz reference): the
// step response (eps = 1e-2 from the stress-free state) of the coupled
// flow-shell solver against the linearised formula of
// doc/theory/reduced-model.md,
//   omega0^2 = 3 gamma P_G0 - 2/We + 4 G,   beta = 2/Re + 2/Re_s,
// and against the reduced model's own step response. Frequency and decay
// rate from the zero crossings and extrema of R(t) - R_eq (tests/damped_fit.h).
// Coarse mesh, fixed steps 0.03 (omega0 dt = 0.06: BDF2 phase error ~3e-4).

#include <fstream>
#include <iomanip>

#include "../damped_fit.h"
#include "../tests.h"
#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Fitted frequency and decay rate to 1e-6 relative (Newton and GMRES
  // tolerances are far below; their distance to the formula is 1e-4).
  std::ofstream            out = golden_output(1e-6, 1e-12);
  const PhysicalParameters physical;
  Forcing                  forcing;
  forcing.type      = Forcing::Type::step;
  forcing.amplitude = 1e-2;
  forcing.periods   = 2.6; // about five breathing periods
  SphereRun run(
    physical, forcing, Resolution(), fixed_steps(0.03), MPI_COMM_WORLD);
  const auto   bubble = run.reduced_model();
  const double R_eq =
    bubble.equilibrium_radius(run.scales.P_st * (1. + forcing.amplitude));
  std::vector<double> t, x, x_reduced;
  max_radius_error(run, forcing, [&](const double time, const double R) {
    t.push_back(time);
    x.push_back(R - R_eq);
  });
  reduced::RadialIntegrator oracle(bubble,
                                   forcing,
                                   run.scales.P_st,
                                   reduced::RadialState());
  for (const double time : t)
    {
      oracle.advance_to(time);
      x_reduced.push_back(oracle.state().R - R_eq);
    }
  const DampedFit coupled = fit_damped_oscillation(t, x);
  const DampedFit reduced = fit_damped_oscillation(t, x_reduced);
  const auto     &m       = run.scene.material;
  const double    omega0_formula =
    std::sqrt(3. * run.scales.gamma * run.initial_gas_pressure() -
              2. * m.inv_We + 4. * m.G);
  const double beta_formula = 2. / run.scales.Re + 2. * m.inv_Re_s;
  auto         omega0       = [](const DampedFit &f) {
    return std::sqrt(f.omega_d * f.omega_d + f.beta * f.beta);
  };
  const double e_omega = std::abs(omega0(coupled) / omega0_formula - 1.);
  const double e_beta  = std::abs(coupled.beta / beta_formula - 1.);
  const double e_omega_reduced =
    std::abs(omega0(coupled) / omega0(reduced) - 1.);
  const double e_beta_reduced = std::abs(coupled.beta / reduced.beta - 1.);
  std::cout << "coupled: omega0 " << omega0(coupled) << ", beta "
            << coupled.beta << " (" << coupled.n_crossings
            << " crossings); reduced: omega0 " << omega0(reduced) << ", beta "
            << reduced.beta << "; formula: omega0 " << omega0_formula
            << ", beta " << beta_formula << std::endl
            << "relative differences: to the formula " << e_omega << ", "
            << e_beta << "; to the reduced model " << e_omega_reduced << ", "
            << e_beta_reduced << std::endl;
  out << "coupled: omega0 = " << omega0(coupled) << ", beta = " << coupled.beta
      << "; reduced: omega0 = " << omega0(reduced)
      << ", beta = " << reduced.beta << "; formula: omega0 = " << omega0_formula
      << ", beta = " << beta_formula << std::endl;
  out
    << "f0 = " << std::setprecision(4)
    << omega0_formula * physical.frequency_MHz
    << " MHz: coupled step response within 0.5 % of the formula in frequency: "
    << (e_omega < 5e-3) << ", within 3 % in decay rate: " << (e_beta < 3e-2)
    << std::endl
    << "and as close to the reduced model's step response: "
    << (e_omega_reduced < 5e-3 && e_beta_reduced < 3e-2) << std::endl;
  MBSHELL_CHECK(coupled.n_crossings >= 8, "too few oscillations");
  MBSHELL_CHECK(e_omega < 5e-3 && e_beta < 3e-2 && e_omega_reduced < 5e-3 &&
                  e_beta_reduced < 3e-2,
                "resonance");
}
