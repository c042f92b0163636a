#ifndef mbshell_flow_laplace_motion_h
#define mbshell_flow_laplace_motion_h

#include <mbshell/flow/mesh_motion.h>

namespace mbshell
{
  namespace flow
  {
    /**
     * The Laplace mesh motion: d solves div(kappa grad d) = 0 with the
     * boundary data (MeshMotion). The extension is linear in the data: with
     * an affine followed motion an update is a combination of the column
     * extensions, and a correction is an update.
     */
    class LaplaceMotion final : public MeshMotion
    {
    public:
      LaplaceMotion(const dealii::parallel::distributed::Triangulation<2> &tria,
                    const double       stiffening    = 1.,
                    const std::string &direct_solver = "Amesos_Klu");

      void
      update(const dealii::Vector<double> &Y) override;
      void
      correct(const dealii::Vector<double> &Y) override;
      MeshMotionType
      motion_type() const override
      {
        return MeshMotionType::laplace;
      }

    private:
      void
      move_to(const dealii::AffineConstraints<double> &c) override;
    };
  } // namespace flow
} // namespace mbshell

#endif
