#ifndef mbshell_shell_contact_parameters_h
#define mbshell_shell_contact_parameters_h

#include <deal.II/lac/vector.h>

#include <mbshell/core/selection.h>

#include <memory>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  struct Scales;

  namespace shell
  {
    class BSplineCurve;
    class ContactBarrier;

    /// d_eff / R0 = 3 sqrt(k_b / chi): the thickness of a thin shell of an
    /// incompressible elastic material (nu = 1/2) with the case's area
    /// dilatation and bending moduli (k_b / chi = d^2 / (6 (1 + nu))).
    double
    effective_thickness(const Scales &scales);

    /**
     * The Contact subsection: what happens when the shell reaches itself.
     * stop: the shell has no contact law, and a run ends where it crosses
     * itself. barrier: the stored energy holds a ContactBarrier with the
     * gap d_hat = Gap x d_eff and the stiffness kappa = Stiffness x 2 pi
     * P_st / d_hat, so that its response in units of eps does not depend
     * on the frequency scale (what Stiffness = 1 does: doc/contact.md).
     */
    struct ContactParameters
    {
      enum class Mode
      {
        stop,
        barrier
      };
      static const SelectionNames<Mode> mode_names;

      Mode         mode                = Mode::stop;
      double       gap                 = 1.;
      double       stiffness           = 1.;
      unsigned int samples_per_element = 4;

      void
      add_parameters(dealii::ParameterHandler &prm);

      /// Throws BadParameter for barrier if the case has no thickness to
      /// set the gap by (kb = 0 or chi = 0): before anything is written,
      /// and by --validate.
      void
      check(const Scales &scales) const;

      /// The barrier of the shell for the case (built in either mode; the
      /// shell's energy holds it only with barrier). nullptr for stop if
      /// the case has no thickness (kb = 0); throws BadParameter for
      /// barrier then.
      std::shared_ptr<const ContactBarrier>
      make_barrier(const BSplineCurve           &curve,
                   const dealii::Vector<double> &q_ref,
                   const Scales                 &scales) const;
    };
  } // namespace shell
} // namespace mbshell

#endif
