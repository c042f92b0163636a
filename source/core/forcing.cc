#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/forcing.h>
#include <mbshell/core/parameters.h>

#include <cmath>

namespace mbshell
{
  const SelectionNames<Forcing::Type> Forcing::type_names =
    {{Type::acoustic, "acoustic"}, {Type::step, "step"}};
  const SelectionNames<Forcing::InitialState> Forcing::initial_state_names = {
    {InitialState::stress_free, "stress-free"},
    {InitialState::static_equilibrium, "static"}};

  double
  Forcing::far_field_pressure(const double t, const double P_st) const
  {
    return type == Type::acoustic ? P_st * (1. + amplitude * std::cos(t)) :
                                    P_st * (1. + amplitude);
  }

  double
  Forcing::end_time() const
  {
    return 2. * M_PI * periods;
  }

  void
  Forcing::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    prm.enter_subsection("Forcing");
    add_selection(prm,
                  "Type",
                  type,
                  type_names,
                  "acoustic: P_inf = P_st (1 + eps cos(omega t)); step: "
                  "P_inf = P_st (1 + eps) for t > 0. omega = 2 pi f with "
                  "f the case's Frequency.");
    add_parameter(prm,
                  "Amplitude",
                  amplitude,
                  "eps, relative to the ambient pressure.",
                  Double(-0.99, 10.));
    add_selection(prm,
                  "Initial state",
                  initial_state,
                  initial_state_names,
                  "Start at rest from the stress-free shape, or from the "
                  "static equilibrium at 'Initial eps'.");
    add_parameter(prm,
                  "Initial eps",
                  initial_eps,
                  "Overpressure of the static initial state (used with "
                  "Initial state = static).",
                  Double(-0.99, 10.));
    add_parameter(prm,
                  "Duration in periods",
                  periods,
                  "Simulated time in forcing periods 1/f.",
                  Double(0.));
    prm.leave_subsection();
  }

  void
  Forcing::check() const
  {
    if (!(periods > 0.))
      throw BadParameter("Forcing/Duration in periods",
                         format(periods),
                         "a positive number of periods");
  }
} // namespace mbshell
