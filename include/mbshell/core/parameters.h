#ifndef mbshell_core_parameters_h
#define mbshell_core_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/selection.h>

#include <memory>
#include <string>
#include <type_traits>

namespace mbshell
{
  /**
   * Patterns::Double whose description prints its bounds to the digits
   * that read back as the same double. deal.II prints 6 digits, so a bound
   * of 5/3 reads "1.66667", which the pattern itself rejects.
   */
  class ExactDouble : public dealii::Patterns::Double
  {
  public:
    ExactDouble(const double lower_bound, const double upper_bound);

    std::string
    description(const OutputStyle style = Machine) const override;

    std::unique_ptr<dealii::Patterns::PatternBase>
    clone() const override;

  private:
    const double lower, upper;
  };

  /// The shortest decimal text that reads back as x (deal.II prints 6
  /// digits).
  std::string
  exact_text(const double x);

  /**
   * ParameterHandler::add_parameter, but a double's default is printed with
   * exact_text(), so that the printed parameters (parameters.prm, the
   * checkpoint's identity) hold the values the run used, not 6-digit
   * roundings of them.
   */
  template <typename T>
  void
  add_parameter(dealii::ParameterHandler            &prm,
                const std::string                   &entry,
                T                                   &value,
                const std::string                   &documentation,
                const dealii::Patterns::PatternBase &pattern =
                  *dealii::Patterns::Tools::Convert<T>::to_pattern())
  {
    if constexpr (std::is_same_v<T, double>)
      {
        prm.declare_entry(entry, exact_text(value), pattern, documentation);
        prm.add_action(entry, [&value](const std::string &text) {
          value = dealii::Patterns::Tools::Convert<double>::to_value(text);
        });
      }
    else
      prm.add_parameter(entry, value, documentation, pattern);
  }

  /**
   * Declare a selection entry bound to an enumeration, as
   * ParameterHandler::add_parameter binds a number: its default is the
   * value's name, its pattern the table's names, and reading the file sets
   * the value. Include only in .cc files (parameter_handler.h is heavy).
   */
  template <typename Enum>
  void
  add_selection(dealii::ParameterHandler   &prm,
                const std::string          &entry,
                Enum                       &value,
                const SelectionNames<Enum> &names,
                const std::string          &documentation)
  {
    prm.declare_entry(entry,
                      selection_name(value, names),
                      dealii::Patterns::Selection(selection_pattern(names)),
                      documentation);
    prm.add_action(entry, [&value, &names, entry](const std::string &text) {
      value = parse_selection(text, names, entry);
    });
  }
} // namespace mbshell

#endif
