// Shape oscillations of an uncoated bubble (chi = 0, k_b = 0, no shell
// viscosity: surface tension only) started at rest from a small P_n
// perturbation of the sphere, n = 2, 3, 4, at Re ~ 1e4 (liquid viscosity
// 1e-5 Pa s). The mode amplitude a_n(t) is fitted by a damped cosine over
// three Lamb periods and compared with
// * Lamb's frequency omega_n^2 = (n - 1)(n + 1)(n + 2) / We (within 1 %) and
//   the weak-viscosity decay rate (n + 2)(2n + 1) / Re (within 5 %);
// * the exact normal mode of the linear viscous problem (reduced::
//   normal_mode, doc/theory/shape-oscillations.md), which at this Re lies
//   0.01 % below Lamb's frequency and 3 % below the weak-viscosity rate:
//   frequency within 0.5 %, decay rate within 2 %.
// The massless shell without stiffness leaves the liquid's shear stress on
// it zero: no slip with it is a clean interface for the liquid.

#include <deal.II/base/table_handler.h>

#include <mbshell/reduced/shape_oscillation.h>
#include <mbshell/shell/shape_modes.h>

#include <cstdlib>
#include <fstream>

#include "../damped_fit.h"
#include "../tests.h"
#include "dynamics_tests.h"

using namespace mbshell;
using namespace dynamics_tests;

namespace
{
  double
  legendre(const unsigned int n, const double c)
  {
    return n == 2 ? 0.5 * (3. * c * c - 1.) :
           n == 3 ? 0.5 * (5. * c * c * c - 3. * c) :
                    (35. * std::pow(c, 4) - 30. * c * c + 3.) / 8.;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Fitted frequencies and decay rates to 1e-6 relative, their relative
  // distances to the references (some 1e-3) to 1e-6 absolute: the Newton
  // error left by the stopping test moves those by 2e-7.
  std::ofstream out = golden_output(1e-6, 1e-6);
  // Optional arguments for studies by hand: one mode, steps per period,
  // periods, liquid viscosity (Pa s), shell elements (default 8 n), first
  // cell.
  const std::vector<unsigned int> modes =
    argc > 1 ? std::vector<unsigned int>{unsigned(std::atoi(argv[1]))} :
               std::vector<unsigned int>{2, 3, 4};
  const double       steps_per_period = argc > 2 ? std::atof(argv[2]) : 150.;
  const double       periods          = argc > 3 ? std::atof(argv[3]) : 3.;
  PhysicalParameters physical;
  physical.chi       = 0.;
  physical.k_b       = 0.;
  physical.mu_s      = 0.;
  physical.mu_sh     = 0.;
  physical.mu        = argc > 4 ? std::atof(argv[4]) : 1e-5;
  const double delta = 2e-3; // initial amplitude (units of R0)

  dealii::TableHandler table;
  bool                 lamb_ok = true, normal_mode_ok = true;
  for (const unsigned int n : modes)
    {
      // 8 n shell elements, 16 per wavelength of P_n along the meridian
      // (16 elements for n = 4 leave 8 % too much damping).
      Resolution r;
      r.shell_elements  = argc > 5 ? std::atoi(argv[5]) : 8 * n;
      r.interface_faces = 2 * r.shell_elements;
      r.first_cell      = argc > 6 ? std::atof(argv[6]) : 0.01;
      r.growth          = 1.2;
      const Scales sc(physical);
      const double omega_lamb = reduced::lamb_frequency(n, sc.We);
      const double beta_weak  = reduced::weak_viscosity_damping(n, sc.Re);
      const std::complex<double> mode   = reduced::normal_mode(n, sc.Re, sc.We);
      const double               period = 2. * M_PI / omega_lamb;
      Forcing                    forcing; // constant P_inf = P_st
      forcing.type      = Forcing::Type::step;
      forcing.amplitude = 0.;
      forcing.periods   = periods * period / (2. * M_PI);
      // The sphere's material points displaced radially by delta P_n.
      const shell::ReferenceShapeParameters labels;
      const InitialShape perturbed = [&](const shell::BSplineCurve &curve) {
        const auto radius = [&](const double xi) {
          return 1. + delta * legendre(n, std::cos(labels.theta_of_xi(xi)));
        };
        return curve.interpolate(
          [&](const double xi) {
            return radius(xi) * std::sin(labels.theta_of_xi(xi));
          },
          [&](const double xi) {
            return radius(xi) * std::cos(labels.theta_of_xi(xi));
          });
      };
      SphereRun           run(physical,
                    forcing,
                    r,
                    fixed_steps(period / steps_per_period),
                    MPI_COMM_WORLD,
                    labels,
                    flow::LinearSolverType::gmres,
                    perturbed);
      std::vector<double> t, a;
      unsigned int        newton = 0;
      run.bubble->integrator().run(
        forcing.end_time(), [&](const time::StepReport &s) {
          t.push_back(s.t);
          a.push_back(
            shell::shape_modes(run.scene.model, run.bubble->shape(), n)[n]);
          newton += s.newton_iterations;
        });
      // From a quarter period on (the start from rest).
      const DampedFit fit   = least_squares_damped_fit(t, a, 0.25 * period);
      const double    omega = std::hypot(fit.omega_d, fit.beta);
      const double    omega_mode = std::abs(mode), beta_mode = -mode.real();
      const double    d_lamb    = omega / omega_lamb - 1.,
                   d_weak       = fit.beta / beta_weak - 1.,
                   d_mode_omega = omega / omega_mode - 1.,
                   d_mode_beta  = fit.beta / beta_mode - 1.;
      lamb_ok = lamb_ok && std::abs(d_lamb) < 1e-2 && std::abs(d_weak) < 5e-2;
      normal_mode_ok = normal_mode_ok && std::abs(d_mode_omega) < 5e-3 &&
                       std::abs(d_mode_beta) < 2e-2;
      table.add_value("n", n);
      table.add_value("omega", omega);
      table.add_value("Lamb", omega_lamb);
      table.add_value("normal mode", omega_mode);
      table.add_value("beta", fit.beta);
      table.add_value("weak viscosity", beta_weak);
      table.add_value("normal mode beta", beta_mode);
      table.add_value("omega/Lamb-1", d_lamb);
      table.add_value("beta/weak-1", d_weak);
      table.add_value("omega/mode-1", d_mode_omega);
      table.add_value("beta/mode-1", d_mode_beta);
      table.add_value("Newton/step", double(newton) / t.size());
      std::cout << "n = " << n << ": Re = " << sc.Re << ", We = " << sc.We
                << ", " << t.size() << " steps" << std::endl;
    }
  for (const char *c : {"omega",
                        "Lamb",
                        "normal mode",
                        "beta",
                        "weak viscosity",
                        "normal mode beta"})
    table.set_precision(c, 6);
  for (const char *c :
       {"omega/Lamb-1", "beta/weak-1", "omega/mode-1", "beta/mode-1"})
    {
      table.set_scientific(c, true);
      table.set_precision(c, 2);
    }
  table.set_precision("Newton/step", 2);
  table.write_text(std::cout);
  // The golden table without the iteration counts.
  table.set_column_order({"n",
                          "omega",
                          "Lamb",
                          "normal mode",
                          "beta",
                          "weak viscosity",
                          "normal mode beta",
                          "omega/Lamb-1",
                          "beta/weak-1",
                          "omega/mode-1",
                          "beta/mode-1"});
  for (const char *c :
       {"omega/Lamb-1", "beta/weak-1", "omega/mode-1", "beta/mode-1"})
    table.set_precision(c, 6);
  for (const char *c : {"omega", "beta"})
    table.set_precision(c, 9);
  table.write_text(out);
  out << "frequency within 1 % of Lamb and decay rate within 5 % of the "
         "weak-viscosity rate, n = 2, 3, 4: "
      << lamb_ok << std::endl
      << "frequency within 0.5 % and decay rate within 2 % of the viscous "
         "normal mode: "
      << normal_mode_ok << std::endl;
  MBSHELL_CHECK(lamb_ok && normal_mode_ok, "shape oscillation");
}
