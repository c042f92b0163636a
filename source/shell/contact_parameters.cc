#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/contact_barrier.h>
#include <mbshell/shell/contact_parameters.h>

#include <cmath>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    const SelectionNames<ContactParameters::Mode>
      ContactParameters::mode_names = {{Mode::stop, "stop"},
                                       {Mode::barrier, "barrier"}};

    double
    effective_thickness(const Scales &scales)
    {
      return 3. * std::sqrt(scales.K_B / scales.G);
    }

    void
    ContactParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      add_selection(prm,
                    "Self-contact",
                    mode,
                    mode_names,
                    "stop: the shell has no contact law, and a run ends "
                    "where the shell crosses itself; barrier: a log barrier "
                    "of the distance between non-neighbouring pieces of the "
                    "shell keeps them apart (doc/contact.md).");
      add_parameter(prm,
                    "Gap",
                    gap,
                    "The distance d_hat below which the barrier acts, in "
                    "units of the effective shell thickness d_eff = 3 "
                    "sqrt(kb / chi): 1 makes the shell's faces touch when "
                    "the barrier begins.",
                    ExactDouble(1e-3, 10.));
      add_parameter(prm,
                    "Stiffness",
                    stiffness,
                    "The barrier's strength kappa in units of 2 pi P_st / "
                    "d_hat (so that its response in units of eps does not "
                    "depend on the frequency scale). With 1 the compressed "
                    "Case II shell keeps its poles 0.85-0.76 d_hat apart "
                    "for eps 4.25-8 (doc/contact.md).",
                    ExactDouble(1e-6, 1e6));
      add_parameter(prm,
                    "Samples per element",
                    samples_per_element,
                    "Vertices of the contact polygon per shell element.",
                    Patterns::Integer(1, 16));
      prm.leave_subsection();
    }

    void
    ContactParameters::check(const Scales &scales) const
    {
      // A shell without bending stiffness has no thickness to set the gap.
      if (mode == Mode::barrier && !(gap * effective_thickness(scales) > 0.))
        throw BadParameter("Contact/Self-contact",
                           "barrier",
                           "stop for a shell without bending modulus or area "
                           "dilatation modulus (the gap is a multiple of "
                           "d_eff = 3 sqrt(kb / chi), which is then 0 or "
                           "undefined)");
    }

    std::shared_ptr<const ContactBarrier>
    ContactParameters::make_barrier(const BSplineCurve   &curve,
                                    const Vector<double> &q_ref,
                                    const Scales         &scales) const
    {
      check(scales);
      const double d_hat = gap * effective_thickness(scales);
      if (!(d_hat > 0.))
        return nullptr;
      return std::make_shared<const ContactBarrier>(curve,
                                                    q_ref,
                                                    d_hat,
                                                    stiffness * 2. *
                                                      numbers::PI *
                                                      scales.P_st / d_hat,
                                                    samples_per_element);
    }
  } // namespace shell
} // namespace mbshell
