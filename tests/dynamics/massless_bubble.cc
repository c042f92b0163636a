// The massless dimpled bubble (Case I, north-pole dimple, 1 MHz, eps = 0.5,
// 40 steps of T/100 from the stress-free state): the shell has no mass and
// rigid translation does no internal work, so the liquid's total force
// F_P + F_V vanishes at every step (to the Newton tolerance: the z-sum of the
// shell rows is that force); the gas obeys P_G V^gamma = const exactly; and
// the shell's volume equals the volume enclosed by the fluid mesh boundary
// (Q2 interpolant of the spline at the nodes) to O(h^3). The forces
// themselves are not small: the bubble is not spherical.

#include <fstream>

#include "../tests.h"

#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // |F_P| and the volume mismatch to 1e-6 relative.
  std::ofstream            out = golden_output(1e-6, 1e-10);
  const PhysicalParameters physical;
  Forcing                  forcing;
  forcing.amplitude = 0.5;
  forcing.periods   = 0.4;
  shell::ReferenceShapeParameters dimple;
  dimple.location = shell::ReferenceShapeParameters::Location::north;
  Resolution r;
  r.shell_elements  = 16;
  r.interface_faces = 32;
  SphereRun    run(physical,
                forcing,
                r,
                fixed_steps(2. * M_PI / 100.),
                MPI_COMM_WORLD,
                dimple);
  const auto  &solver = run.bubble->integrator();
  const auto  &shell  = run.scene.model;
  const double PV0    = run.initial_gas_pressure() *
                     std::pow(shell.reference_volume(), run.scales.gamma);
  double max_force = 0., max_net = 0., max_volume = 0., max_mass = 0.;
  run.bubble->integrator().run(
    forcing.end_time(), [&](const time::StepReport &) {
      const auto   F = flow::interface_integrals(solver.navier_stokes(),
                                               solver.last_step_data(),
                                               solver.solution());
      const auto   q = run.bubble->shape();
      const double V = shell.volume(q);
      max_force      = std::max(max_force, std::abs(F.F_P));
      max_net        = std::max(max_net, std::abs(F.F_P + F.F_V));
      max_volume =
        std::max(max_volume,
                 std::abs(solver.mesh_motion().enclosed_volume() - V) / V);
      max_mass = std::max(max_mass,
                          std::abs(run.bubble->coupling().gas_pressure(q) *
                                     std::pow(V, run.scales.gamma) / PV0 -
                                   1.));
    });
  std::cout << "max |F_P| " << max_force << ", max |F_P + F_V| " << max_net
            << ", max volume mismatch " << max_volume << ", gas mass "
            << max_mass << std::endl;
  // The force balance and the gas mass are checked below against their
  // bounds, not recorded: their size is the Newton iteration's error left.
  out << "max |F_P| = " << max_force
      << ", max |V_mesh/V_shell - 1| = " << max_volume << std::endl;
  out << "forces are not small: " << (max_force > 1e-3) << std::endl
      << "F_P + F_V below 1e-6 |F_P|: " << (max_net < 1e-6 * max_force)
      << std::endl
      << "shell volume = mesh volume within 1e-4: " << (max_volume < 1e-4)
      << std::endl
      << "gas mass exact to 1e-12: " << (max_mass < 1e-12) << std::endl;
  MBSHELL_CHECK(max_force > 1e-3 && max_net < 1e-6 * max_force &&
                  max_volume < 1e-4 && max_mass < 1e-12,
                "massless bubble");
}
