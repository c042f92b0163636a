#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/shell/membrane_law.h>

#include <Sacado.hpp>

#include <utility>

namespace mbshell
{
  namespace shell
  {
    namespace
    {
      template <std::size_t... I>
      std::array<MembraneLaw, sizeof...(I)>
      all_laws(std::index_sequence<I...>)
      {
        return {MembraneLaw(std::in_place_index<I>)...};
      }

      /// Every alternative of the variant, default-constructed.
      std::array<MembraneLaw, std::variant_size_v<MembraneLaw>>
      default_laws()
      {
        return all_laws(
          std::make_index_sequence<std::variant_size_v<MembraneLaw>>());
      }

      /// The constants of a law (a copy: constants() binds its members).
      std::vector<std::pair<std::string, double>>
      constant_values(MembraneLaw law)
      {
        std::vector<std::pair<std::string, double>> values;
        std::visit(
          [&](auto &l) {
            for (const auto &c : l.constants())
              values.emplace_back(c.entry, *c.value);
          },
          law);
        return values;
      }
    } // namespace

    void
    membrane_tensions(const MembraneLaw &law,
                      const double       G,
                      const double       ls,
                      const double       lp,
                      double            &tau_s,
                      double            &tau_p)
    {
      using AD = Sacado::Fad::SFad<double, 2>;
      const AD ls_ad(2, 0, ls), lp_ad(2, 1, lp);
      const AD W = membrane_energy(law, G, ls_ad, lp_ad);
      tau_s      = W.dx(0) / lp;
      tau_p      = W.dx(1) / ls;
    }

    std::string
    membrane_law_name(const MembraneLaw &law)
    {
      return std::visit([](const auto &l) -> std::string { return l.name; },
                        law);
    }

    MembraneLawParameters::MembraneLawParameters()
      : laws(default_laws())
    {
    }

    void
    MembraneLawParameters::add_parameters(dealii::ParameterHandler &prm)
    {
      std::string names, formulas;
      for (const auto &law : laws)
        {
          const std::string n = membrane_law_name(law);
          names += (names.empty() ? "" : "|") + n;
          formulas +=
            (formulas.empty() ? "" : "; ") + n + ": " +
            std::visit([](const auto &l) -> std::string { return l.formula; },
                       law);
        }
      prm.enter_subsection("Case");
      mbshell::add_parameter(prm,
                             "Membrane law",
                             name,
                             "The elastic membrane law (doc/theory/model.md "
                             "§3). " +
                               formulas + ".",
                             dealii::Patterns::Selection(names));
      for (auto &law : laws)
        std::visit(
          [&](auto &l) {
            for (const auto &c : l.constants())
              mbshell::add_parameter(prm,
                                     c.entry,
                                     *c.value,
                                     c.documentation + " (" + l.name + " only)",
                                     dealii::Patterns::Double(c.lower,
                                                              c.upper));
          },
          law);
      prm.leave_subsection();
    }

    void
    MembraneLawParameters::check() const
    {
      const auto defaults = default_laws();
      for (unsigned int k = 0; k < laws.size(); ++k)
        {
          const std::string n = membrane_law_name(laws[k]);
          if (n == name)
            continue;
          const auto read     = constant_values(laws[k]);
          const auto expected = constant_values(defaults[k]);
          for (unsigned int c = 0; c < read.size(); ++c)
            if (read[c].second != expected[c].second)
              throw BadParameter("Case/" + read[c].first,
                                 format(read[c].second),
                                 "its default " + format(expected[c].second) +
                                   " with Case/Membrane law = " + name +
                                   " (it is used only by the " + n + " law)");
        }
    }

    MembraneLaw
    MembraneLawParameters::law() const
    {
      for (const auto &l : laws)
        if (membrane_law_name(l) == name)
          return l;
      throw BadParameter("Case/Membrane law", name, "one of the laws' names");
    }
  } // namespace shell
} // namespace mbshell
