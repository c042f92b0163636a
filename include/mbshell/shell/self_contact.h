#ifndef mbshell_shell_self_contact_h
#define mbshell_shell_self_contact_h

#include <deal.II/lac/vector.h>

#include <mbshell/shell/bspline_curve.h>

#include <string>

namespace mbshell
{
  namespace shell
  {
    /**
     * Whether the shell q touches itself, which the model has no law for
     * (it has no contact): the north pole (xi = 0) at or below the south
     * pole, the meridian across the axis (x < 0), or two non-adjacent
     * pieces of the meridian crossing (4 chords per element). Returns
     * the diagnosis, or an empty string for a valid shell.
     */
    std::string
    self_contact(const BSplineCurve &curve, const dealii::Vector<double> &q);
  } // namespace shell
} // namespace mbshell

#endif
