#ifndef mbshell_core_parameters_h
#define mbshell_core_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/selection.h>

#include <string>

namespace mbshell
{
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
