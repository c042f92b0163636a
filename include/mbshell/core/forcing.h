#ifndef mbshell_core_forcing_h
#define mbshell_core_forcing_h

#include <mbshell/core/selection.h>
#include <mbshell/core/settling.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  /**
   * The far-field pressure signal of a dynamic run (model.md §7), in
   * dimensionless time (unit 1/omega, so one forcing period is 2 pi):
   * acoustic P_inf = P_st (1 + eps cos t) or a step P_inf = P_st (1 + eps),
   * for t > 0, from the stress-free state at rest or from the static
   * equilibrium at another overpressure eps_0.
   */
  struct Forcing
  {
    enum class Type
    {
      acoustic,
      step
    };
    enum class InitialState
    {
      stress_free,
      static_equilibrium
    };
    static const SelectionNames<Type>         type_names;
    static const SelectionNames<InitialState> initial_state_names;

    Type         type          = Type::acoustic;
    double       amplitude     = 0.1; // eps
    InitialState initial_state = InitialState::stress_free;
    double       initial_eps   = 0.; // eps_0 of a static start
    double       periods       = 3.; // duration in forcing periods
    /// Duration in periods = until settled: the run stops once its speed
    /// has settled by the rule (or at its Maximum periods, then periods).
    bool         until_settled = false;
    SettlingRule settling;

    /// P_inf(t) for t > 0.
    double
    far_field_pressure(const double t, const double P_st) const;

    /// The overpressure of the initial static equilibrium (0: stress-free).
    double
    initial_overpressure() const
    {
      return initial_state == InitialState::static_equilibrium ? initial_eps :
                                                                 0.;
    }

    /// The simulated duration in units of 1/omega.
    double
    end_time() const;

    /// The Forcing subsection, bound to the members.
    void
    add_parameters(dealii::ParameterHandler &prm);
    /// Cross-checks after reading (throws BadParameter); an until-settled
    /// run's duration becomes its Maximum periods.
    void
    check();
  };
} // namespace mbshell

#endif
