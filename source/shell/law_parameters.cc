#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/shell/law_parameters.h>

#include <utility>
#include <vector>

namespace mbshell
{
  namespace shell
  {
    namespace
    {
      template <typename Law, std::size_t... I>
      std::array<Law, sizeof...(I)>
      all_laws(std::index_sequence<I...>)
      {
        return {{Law(std::in_place_index<I>)...}};
      }

      /// Every alternative of the law list, default-constructed.
      template <typename Law>
      std::array<Law, std::variant_size_v<Law>>
      default_laws()
      {
        return all_laws<Law>(
          std::make_index_sequence<std::variant_size_v<Law>>());
      }

      /// A constant's value as a prm file writes it.
      std::string
      text(const LawConstant &c)
      {
        return std::visit(
          [](const auto *v) -> std::string {
            if constexpr (std::is_same_v<decltype(v), const bool *>)
              return *v ? "true" : "false";
            else
              return format(*v);
          },
          c.value);
      }

      /// The constants of a law as (entry, value) (a copy: constants()
      /// binds its members).
      template <typename Law>
      std::vector<std::pair<std::string, std::string>>
      constant_values(Law law)
      {
        std::vector<std::pair<std::string, std::string>> values;
        std::visit(
          [&](auto &l) {
            for (const auto &c : l.constants())
              values.emplace_back(c.entry, text(c));
          },
          law);
        return values;
      }
    } // namespace

    template <typename Law>
    LawParameters<Law>::LawParameters(const std::string &selection,
                                      const std::string &description)
      : name(law_name(Law()))
      , selection(selection)
      , description(description)
      , laws(default_laws<Law>())
    {
    }

    template <typename Law>
    void
    LawParameters<Law>::add_parameters(dealii::ParameterHandler &prm)
    {
      std::string names, formulas;
      for (const auto &law : laws)
        {
          const std::string n = law_name(law);
          names += (names.empty() ? "" : "|") + n;
          formulas +=
            (formulas.empty() ? "" : "; ") + n + ": " +
            std::visit([](const auto &l) -> std::string { return l.formula; },
                       law);
        }
      prm.enter_subsection("Case");
      mbshell::add_parameter(prm,
                             selection,
                             name,
                             description + " " + formulas + ".",
                             dealii::Patterns::Selection(names));
      for (auto &law : laws)
        std::visit(
          [&](auto &l) {
            for (const auto &c : l.constants())
              {
                const std::string doc =
                  c.documentation + " (" + l.name + " only)";
                if (std::holds_alternative<bool *>(c.value))
                  mbshell::add_parameter(prm,
                                         c.entry,
                                         *std::get<bool *>(c.value),
                                         doc);
                else
                  mbshell::add_parameter(prm,
                                         c.entry,
                                         *std::get<double *>(c.value),
                                         doc,
                                         dealii::Patterns::Double(c.lower,
                                                                  c.upper));
              }
          },
          law);
      prm.leave_subsection();
    }

    template <typename Law>
    void
    LawParameters<Law>::check() const
    {
      const auto defaults = default_laws<Law>();
      for (unsigned int k = 0; k < laws.size(); ++k)
        {
          const std::string n = law_name(laws[k]);
          if (n == name)
            continue;
          const auto read     = constant_values(laws[k]);
          const auto expected = constant_values(defaults[k]);
          for (unsigned int c = 0; c < read.size(); ++c)
            if (read[c].second != expected[c].second)
              throw BadParameter("Case/" + read[c].first,
                                 read[c].second,
                                 "its default " + expected[c].second +
                                   " with Case/" + selection + " = " + name +
                                   " (it is used only by the " + n + " law)");
        }
    }

    template <typename Law>
    Law
    LawParameters<Law>::law() const
    {
      for (const auto &l : laws)
        if (law_name(l) == name)
          return l;
      throw BadParameter("Case/" + selection, name, "one of the laws' names");
    }

    template class LawParameters<MembraneLaw>;
    template class LawParameters<BendingLaw>;
  } // namespace shell
} // namespace mbshell
