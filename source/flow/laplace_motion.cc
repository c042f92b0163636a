// The Laplace mesh motion (flow/laplace_motion.h).

#include <mbshell/core/exceptions.h>
#include <mbshell/flow/laplace_motion.h>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    LaplaceMotion::LaplaceMotion(
      const parallel::distributed::Triangulation<2> &tria,
      const double                                   stiffening,
      const std::string                             &direct_solver)
      : MeshMotion(tria, stiffening, direct_solver)
    {
    }

    void
    LaplaceMotion::move_to(const AffineConstraints<double> &c)
    {
      Vector d;
      harmonic_extension(c, d);
      set_displacement(d);
    }

    void
    LaplaceMotion::update(const dealii::Vector<double> &Y)
    {
      AssertThrow(following, ExcMessage("MeshMotion::follow() first"));
      if (column_extensions.empty())
        {
          MeshMotion::update(Y);
          return;
        }
      const double shift = following->shift(Y);
      // The Laplace extension is linear in the boundary data.
      Vector d = offset_extension;
      d.add(shift, shift_extension);
      for (unsigned int j = 0; j < Y.size(); ++j)
        if (Y[j] != 0.)
          d.add(Y[j], column_extensions[j]);
      ++total_solves;
      set_displacement(d);
      remember_boundary(Y, shift);
    }

    void
    LaplaceMotion::correct(const dealii::Vector<double> &Y)
    {
      // The extension is linear: a correction is the update.
      update(Y);
    }
  } // namespace flow
} // namespace mbshell
