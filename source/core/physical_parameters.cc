#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/physical_parameters.h>

#include <cmath>

namespace mbshell
{
  using namespace dealii;

  void
  PhysicalParameters::declare_parameters(ParameterHandler &prm)
  {
    const PhysicalParameters d;
    const auto               positive = Patterns::Double(1e-300);
    prm.enter_subsection("Case");
    prm.declare_entry("Equivalent radius R0 (um)",
                      Patterns::Tools::to_string(d.R0_um),
                      positive,
                      "Radius of the sphere with the bubble's initial volume.");
    prm.declare_entry("Area dilatation modulus chi (N/m)",
                      Patterns::Tools::to_string(d.chi),
                      positive,
                      "Shell area dilatation modulus.");
    prm.declare_entry("Bending modulus kb (N m)",
                      Patterns::Tools::to_string(d.k_b),
                      Patterns::Double(0.),
                      "Shell bending modulus.");
    prm.declare_entry("Shell dilatational viscosity mu_s (kg/s)",
                      Patterns::Tools::to_string(d.mu_s),
                      Patterns::Double(0.),
                      "Used by the viscous membrane law (dynamics only).");
    prm.declare_entry("Shell shear viscosity mu_sh (kg/s)",
                      Patterns::Tools::to_string(d.mu_sh),
                      Patterns::Double(0.),
                      "Used by the viscous membrane law (dynamics only).");
    prm.declare_entry("Mooney-Rivlin softness b",
                      Patterns::Tools::to_string(d.softness_b),
                      Patterns::Double(0., 1.),
                      "b = 0 is neo-Hookean.");
    prm.declare_entry("Bending Poisson ratio nu",
                      Patterns::Tools::to_string(d.poisson_nu),
                      Patterns::Double(-1., 1.),
                      "Poisson ratio of the bending law.");
    prm.declare_entry("Surface tension sigma (N/m)",
                      Patterns::Tools::to_string(d.sigma),
                      Patterns::Double(0.),
                      "Gas-liquid surface tension.");
    prm.declare_entry("Liquid density (kg/m3)",
                      Patterns::Tools::to_string(d.rho),
                      positive,
                      "Liquid density rho.");
    prm.declare_entry("Liquid viscosity (Pa s)",
                      Patterns::Tools::to_string(d.mu),
                      positive,
                      "Liquid dynamic viscosity mu.");
    prm.declare_entry("Ambient pressure (Pa)",
                      Patterns::Tools::to_string(d.p_st),
                      positive,
                      "Static ambient pressure p_st.");
    prm.declare_entry("Polytropic exponent gamma",
                      Patterns::Tools::to_string(d.gamma),
                      Patterns::Double(1., 5. / 3.),
                      "Gas law P V^gamma = const.");
    prm.declare_entry("Reference frequency (MHz)",
                      Patterns::Tools::to_string(d.frequency_MHz),
                      positive,
                      "Time scale 1/omega, omega = 2 pi f. Statics: any value; "
                      "results are reported dimensionally.");
    prm.leave_subsection();
  }

  void
  PhysicalParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Case");
    R0_um         = prm.get_double("Equivalent radius R0 (um)");
    chi           = prm.get_double("Area dilatation modulus chi (N/m)");
    k_b           = prm.get_double("Bending modulus kb (N m)");
    mu_s          = prm.get_double("Shell dilatational viscosity mu_s (kg/s)");
    mu_sh         = prm.get_double("Shell shear viscosity mu_sh (kg/s)");
    softness_b    = prm.get_double("Mooney-Rivlin softness b");
    poisson_nu    = prm.get_double("Bending Poisson ratio nu");
    sigma         = prm.get_double("Surface tension sigma (N/m)");
    rho           = prm.get_double("Liquid density (kg/m3)");
    mu            = prm.get_double("Liquid viscosity (Pa s)");
    p_st          = prm.get_double("Ambient pressure (Pa)");
    gamma         = prm.get_double("Polytropic exponent gamma");
    frequency_MHz = prm.get_double("Reference frequency (MHz)");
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
    P_st       = p.p_st / pressure;
    gamma      = p.gamma;
    softness_b = p.softness_b;
    poisson_nu = p.poisson_nu;
  }
} // namespace mbshell
