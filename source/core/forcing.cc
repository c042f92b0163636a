#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/forcing.h>
#include <mbshell/core/parameters.h>

#include <cmath>
#include <stdexcept>
#include <string>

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
    // A number or "until settled": declared as text, read by the action.
    prm.declare_entry(
      "Duration in periods",
      until_settled ? "until settled" : exact_text(periods),
      dealii::Patterns::Anything(),
      "Simulated time in forcing periods 1/f, or 'until settled': the run "
      "stops at the end of the first period at which its speed has settled "
      "by the rule of the Settling subsection, or at its Maximum periods "
      "(doc/sweeps.md, 'Settling').");
    prm.add_action("Duration in periods", [this](const std::string &text) {
      const std::string t = dealii::Utilities::trim(text);
      if (t == "until settled")
        {
          until_settled = true;
          return;
        }
      if (!dealii::Patterns::Double(0.).match(t) || !(std::stod(t) > 0.))
        throw BadParameter("Forcing/Duration in periods",
                           text,
                           "a positive number of periods or 'until settled'");
      until_settled = false;
      periods       = std::stod(t);
    });
    prm.enter_subsection("Settling");
    add_parameter(prm,
                  "Two-period means",
                  settling.two_period_means,
                  "k: the speed has settled when the k two-period means of "
                  "the last 2k periods agree within the tolerances (at "
                  "least two means, so that there is something to compare).",
                  dealii::Patterns::Integer(2, 50));
    add_parameter(prm,
                  "Tolerance",
                  settling.tolerance,
                  "The largest range of those means, relative to their "
                  "mean.",
                  Double(0., 1.));
    add_parameter(prm,
                  "Absolute tolerance (m/s)",
                  settling.absolute_tolerance,
                  "The largest range of those means for a slow run.",
                  Double(0.));
    add_parameter(prm,
                  "Minimum periods",
                  settling.minimum_periods,
                  "A run does not stop as settled before this many periods "
                  "(a transient can look steady for a while).",
                  Double(1.));
    add_parameter(prm,
                  "Maximum periods",
                  settling.maximum_periods,
                  "The duration of a run that has not settled.",
                  Double(1.));
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  Forcing::check()
  {
    if (until_settled)
      {
        if (settling.minimum_periods > settling.maximum_periods)
          throw BadParameter("Forcing/Settling/Minimum periods",
                             format(settling.minimum_periods),
                             "at most Maximum periods (" +
                               format(settling.maximum_periods) + ")");
        if (2. * settling.two_period_means > settling.maximum_periods + 1e-9)
          throw BadParameter("Forcing/Settling/Two-period means",
                             std::to_string(settling.two_period_means),
                             "at most half the Maximum periods (" +
                               format(settling.maximum_periods) + ")");
        periods = settling.maximum_periods;
      }
    if (!(periods > 0.))
      throw BadParameter("Forcing/Duration in periods",
                         format(periods),
                         "a positive number of periods");
  }
} // namespace mbshell
