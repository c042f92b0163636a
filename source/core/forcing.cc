#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/forcing.h>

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
  Forcing::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Selection;
    const Forcing d;
    prm.enter_subsection("Forcing");
    prm.declare_entry("Type",
                      selection_name(d.type, type_names),
                      Selection(selection_pattern(type_names)),
                      "acoustic: P_inf = P_st (1 + eps cos(omega t)); step: "
                      "P_inf = P_st (1 + eps) for t > 0. omega = 2 pi f with "
                      "f the case's Frequency.");
    prm.declare_entry("Amplitude",
                      std::to_string(d.amplitude),
                      Double(-0.99, 10.),
                      "eps, relative to the ambient pressure.");
    prm.declare_entry("Initial state",
                      selection_name(d.initial_state, initial_state_names),
                      Selection(selection_pattern(initial_state_names)),
                      "Start at rest from the stress-free shape, or from the "
                      "static equilibrium at 'Initial eps'.");
    prm.declare_entry("Initial eps",
                      std::to_string(d.initial_eps),
                      Double(-0.99, 10.),
                      "Overpressure of the static initial state (used with "
                      "Initial state = static).");
    prm.declare_entry("Duration in periods",
                      std::to_string(d.periods),
                      Double(0.),
                      "Simulated time in forcing periods 1/f.");
    prm.leave_subsection();
  }

  void
  Forcing::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Forcing");
    type      = parse_selection(prm.get("Type"), type_names, "Forcing/Type");
    amplitude = prm.get_double("Amplitude");
    initial_state = parse_selection(prm.get("Initial state"),
                                    initial_state_names,
                                    "Forcing/Initial state");
    initial_eps   = prm.get_double("Initial eps");
    periods       = prm.get_double("Duration in periods");
    prm.leave_subsection();
    if (!(periods > 0.))
      throw BadParameter("Forcing/Duration in periods",
                         std::to_string(periods),
                         "a positive number of periods");
  }
} // namespace mbshell
