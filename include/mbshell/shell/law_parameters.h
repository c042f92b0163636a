#ifndef mbshell_shell_law_parameters_h
#define mbshell_shell_law_parameters_h

#include <mbshell/shell/constitutive_laws.h>

#include <array>
#include <string>
#include <variant>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace shell
  {
    /// The name of a law of a law list (MembraneLaw, BendingLaw).
    template <typename Law>
    std::string
    law_name(const Law &law)
    {
      return std::visit([](const auto &l) -> std::string { return l.name; },
                        law);
    }

    /**
     * The entries of one law list in the Case subsection: a selection of
     * the laws' names (`Membrane law`, `Bending law`) and every law's
     * constants. The constants of the laws not selected must keep their
     * defaults, since they would be ignored. Instantiated for MembraneLaw
     * and BendingLaw.
     */
    template <typename Law>
    class LawParameters
    {
    public:
      /// selection: the entry that names the law; description: the first
      /// sentence of its documentation.
      LawParameters(const std::string &selection,
                    const std::string &description);

      /// Declares the entries in the Case subsection, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Throws BadParameter for a constant of another law than the
      /// selected one that is not at its default.
      void
      check() const;
      /// The selected law with its constants.
      Law
      law() const;

      /// The selected law's name; the first law of the list by default.
      std::string name;

    private:
      std::string selection;
      std::string description;
      /// One instance of every law, holding the constants as read.
      std::array<Law, std::variant_size_v<Law>> laws;
    };

    /// Both law lists of the shell, as the programs read them.
    struct ShellLawParameters
    {
      LawParameters<MembraneLaw> membrane{
        "Membrane law",
        "The elastic membrane law (doc/theory/model.md §3)."};
      LawParameters<BendingLaw> bending{
        "Bending law",
        "The bending law (doc/theory/model.md §3)."};

      void
      add_parameters(dealii::ParameterHandler &prm)
      {
        membrane.add_parameters(prm);
        bending.add_parameters(prm);
      }
      void
      check() const
      {
        membrane.check();
        bending.check();
      }
      ShellLaws
      laws() const
      {
        return {membrane.law(), bending.law()};
      }
    };
  } // namespace shell
} // namespace mbshell

#endif
