// The assembled Jacobian of the flow equations against central finite
// differences of the residual, on the state of a pulsating sphere (a = 0.3,
// Re = 10) after 20 BDF3 steps: a moved mesh, a nonzero mesh velocity and
// BDF weights. The residual is quadratic in the unknowns (the convection),
// so the central difference is exact up to round-off and the two must agree
// to 1e-8 relative, in random directions that vanish on the constrained
// dofs. A wrong term in the kernel gives a difference of order one.

#include <deal.II/base/mpi.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/time/prescribed_flow.h>

#include <cmath>
#include <fstream>
#include <random>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;
using MPIVector = TrilinosWrappers::MPI::Vector;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                    out  = golden_output(0., 0.);
  const auto                       mesh = polar_mesh(5., 0.1, 1.3, 8, 0);
  flow::FlowParameters             fp;
  fp.Re                = 10.;
  fp.far_field         = flow::FarFieldCondition::traction;
  time::StepControl sc = fixed_steps(0.05);
  sc.order             = 3;
  const flow::PulsatingSphere motion(0.3);
  time::PrescribedFlow        run(
    mesh, fp, sc, motion, [](double) { return 1.; }, MPI_COMM_WORLD);
  time::FlowIntegrator &solver = *run.solver;
  solver.run(1., [](const time::StepReport &) {});

  const flow::AxisymmetricNavierStokes  &ns   = solver.navier_stokes();
  const flow::FlowStepData              &data = solver.last_step_data();
  const MPIVector                       &u    = solver.solution();
  std::mt19937                           random(7);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  bool                                   all_passed = true;
  for (unsigned int direction = 0; direction < 3; ++direction)
    {
      MPIVector v(ns.owned_dofs(), MPI_COMM_WORLD);
      for (const auto i : ns.owned_dofs())
        v[i] = ns.is_constrained(i) ? 0. : uniform(random);
      v.compress(VectorOperation::insert);
      const double h = 1e-3 * std::max(1., u.linfty_norm());
      MPIVector    minus_R, Jv, plus, minus;
      ns.residual_and_jacobian_action(data, u, v, minus_R, &Jv);
      for (const double sign : {1., -1.})
        {
          MPIVector shifted(ns.owned_dofs(), MPI_COMM_WORLD);
          shifted = u;
          shifted.add(sign * h, v);
          MPIVector ghosted = ns.new_vector();
          ghosted           = shifted;
          ns.residual_and_jacobian_action(
            data, ghosted, v, sign > 0 ? plus : minus, nullptr);
        }
      // J v = dR/du v = -(minus_R(u + h v) - minus_R(u - h v)) / 2h
      MPIVector difference(Jv);
      difference.add(1. / (2. * h), plus);
      difference.add(-1. / (2. * h), minus);
      const double relative = difference.linfty_norm() / Jv.linfty_norm();
      std::cout << "direction " << direction << ": |J v| = " << Jv.linfty_norm()
                << ", relative difference " << relative << std::endl;
      const bool passed = relative < 1e-8;
      all_passed        = all_passed && passed;
      out << "direction " << direction
          << ": J v equals the central difference to 1e-8: " << passed
          << std::endl;
    }
  MBSHELL_CHECK(all_passed, "Jacobian differs from the finite differences");
}
