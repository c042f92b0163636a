#ifndef mbshell_core_physical_parameters_h
#define mbshell_core_physical_parameters_h

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  /**
   * The physical case in SI units, as read from a parameter file (model.md
   * §9). Defaults are Case I of the reference study.
   */
  struct PhysicalParameters
  {
    double R0_um         = 3.996;    // equivalent radius (um)
    double chi           = 2.0;      // area dilatation modulus (N/m)
    double k_b           = 7.4e-14;  // bending modulus (N m)
    double mu_s          = 3.144e-9; // shell dilatational viscosity (kg/s)
    double mu_sh         = 3.144e-9; // shell shear viscosity (kg/s)
    double sigma         = 0.051;    // surface tension (N/m)
    double rho           = 1000.0;   // liquid density (kg/m^3)
    double mu            = 1.0e-3;   // liquid viscosity (Pa s)
    double p_st          = 101325.0; // ambient pressure (Pa)
    double gamma         = 1.07;     // polytropic exponent
    double frequency_MHz = 1.0;      // reference (forcing) frequency (MHz)

    /// The Case subsection, bound to the members (read by parse_input). The
    /// membrane and bending laws and their constants are the shell's
    /// (shell::ShellLawParameters, declared in the same subsection).
    void
    add_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Scales and dimensionless groups (model.md §1): length R0, time 1/omega,
   * pressure rho omega^2 R0^2, tension rho omega^2 R0^3. Every conversion
   * between SI and dimensionless values goes through this struct.
   */
  struct Scales
  {
    explicit Scales(const PhysicalParameters &p);

    double length;   // m
    double time;     // s
    double pressure; // Pa
    double tension;  // N/m

    double Re;
    double We;
    double G;
    double K_B;
    double Re_s;
    double Re_sh;
    double P_st;
    double gamma;
  };
} // namespace mbshell

#endif
