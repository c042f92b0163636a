#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/core/physical_parameters.h>

#include <cmath>

namespace mbshell
{
  using namespace dealii;

  void
  PhysicalParameters::add_parameters(ParameterHandler &prm)
  {
    const auto positive = Patterns::Double(1e-300);
    prm.enter_subsection("Case");
    add_parameter(prm,
                  "Equivalent radius R0 (um)",
                  R0_um,
                  "Radius of the sphere with the bubble's initial volume.",
                  positive);
    add_parameter(prm,
                  "Area dilatation modulus chi (N/m)",
                  chi,
                  "Shell area dilatation modulus.",
                  positive);
    add_parameter(prm,
                  "Bending modulus kb (N m)",
                  k_b,
                  "Shell bending modulus.",
                  Patterns::Double(0.));
    add_parameter(prm,
                  "Shell dilatational viscosity mu_s (kg/s)",
                  mu_s,
                  "Used by the viscous membrane law (dynamics only).",
                  Patterns::Double(0.));
    add_parameter(prm,
                  "Shell shear viscosity mu_sh (kg/s)",
                  mu_sh,
                  "Used by the viscous membrane law (dynamics only).",
                  Patterns::Double(0.));
    add_parameter(prm,
                  "Surface tension sigma (N/m)",
                  sigma,
                  "Gas-liquid surface tension.",
                  Patterns::Double(0.));
    add_parameter(
      prm, "Liquid density (kg/m3)", rho, "Liquid density rho.", positive);
    add_parameter(prm,
                  "Liquid viscosity (Pa s)",
                  mu,
                  "Liquid dynamic viscosity mu.",
                  positive);
    add_parameter(prm,
                  "Ambient pressure (Pa)",
                  p_st,
                  "Static ambient pressure p_st.",
                  positive);
    add_parameter(prm,
                  "Polytropic exponent gamma",
                  gamma,
                  "Gas law P V^gamma = const.",
                  ExactDouble(1., 5. / 3.));
    add_parameter(prm,
                  "Reference frequency (MHz)",
                  frequency_MHz,
                  "Time scale 1/omega, omega = 2 pi f. Statics: any value; "
                  "results are reported dimensionally.",
                  positive);
    prm.leave_subsection();
  }

  Scales::Scales(const PhysicalParameters &p)
  {
    const double omega = 2. * numbers::PI * p.frequency_MHz * 1e6;
    length             = p.R0_um * 1e-6;
    time               = 1. / omega;
    pressure           = p.rho * omega * omega * length * length;
    tension            = pressure * length;
    Re                 = p.rho * omega * length * length / p.mu;
    We                 = (p.sigma > 0 ? tension / p.sigma : 1e300);
    G                  = p.chi / tension;
    K_B                = p.k_b / (tension * length * length);
    Re_s = (p.mu_s > 0 ? p.rho * omega * std::pow(length, 3) / p.mu_s : 1e300);
    Re_sh =
      (p.mu_sh > 0 ? p.rho * omega * std::pow(length, 3) / p.mu_sh : 1e300);
    P_st  = p.p_st / pressure;
    gamma = p.gamma;
  }
} // namespace mbshell
