#ifndef mbshell_core_selection_h
#define mbshell_core_selection_h

#include <mbshell/core/exceptions.h>

#include <string>
#include <utility>
#include <vector>

namespace mbshell
{
  /**
   * The names of an enumeration's values as a parameter file spells them:
   * one table per enumeration gives the Patterns::Selection, the default's
   * name and the value of a parsed string, so that a string selection is
   * read once, at parse time, and the code branches on the enumeration.
   */
  template <typename Enum>
  using SelectionNames = std::vector<std::pair<Enum, const char *>>;

  /// "a|b|c" for Patterns::Selection.
  template <typename Enum>
  std::string
  selection_pattern(const SelectionNames<Enum> &names)
  {
    std::string pattern;
    for (const auto &[value, name] : names)
      pattern += (pattern.empty() ? "" : "|") + std::string(name);
    return pattern;
  }

  template <typename Enum>
  std::string
  selection_name(const Enum value, const SelectionNames<Enum> &names)
  {
    for (const auto &[v, name] : names)
      if (v == value)
        return name;
    return "?";
  }

  /// The value named by text; entry names the parameter in the error.
  template <typename Enum>
  Enum
  parse_selection(const std::string          &text,
                  const SelectionNames<Enum> &names,
                  const std::string          &entry)
  {
    for (const auto &[value, name] : names)
      if (text == name)
        return value;
    throw BadParameter(entry, text, "one of " + selection_pattern(names));
  }
} // namespace mbshell

#endif
