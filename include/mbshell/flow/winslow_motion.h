#ifndef mbshell_flow_winslow_motion_h
#define mbshell_flow_winslow_motion_h

#include <mbshell/flow/mesh_motion.h>

#include <memory>

namespace mbshell
{
  namespace flow
  {
    class WinslowMinimiser;

    /**
     * The Winslow mesh motion (MeshMotion, doc/flow.md): d minimises the
     * weighted Winslow functional for the boundary data, reached in load
     * steps from the current mesh, each started from the Laplace extension
     * of the change of the data; a correction is the current mesh plus the
     * Laplace extension of the change, without a solve.
     */
    class WinslowMotion final : public MeshMotion
    {
    public:
      /// tolerance: max-norm of the last Newton update (units of R0).
      WinslowMotion(const dealii::parallel::distributed::Triangulation<2> &tria,
                    const double       stiffening    = 1.,
                    const std::string &direct_solver = "Amesos_Klu",
                    const double       tolerance     = 1e-10);
      ~WinslowMotion() override;

      void
      correct(const dealii::Vector<double> &Y) override;
      MeshMotionType
      motion_type() const override
      {
        return MeshMotionType::winslow;
      }
      unsigned int
      newton_iterations() const override;
      unsigned int
      factorisations() const override;

    private:
      /// Load steps from the current displacement to the data of c.
      void
      move_to(const dealii::AffineConstraints<double> &c) override;
      /// correct(Y) by interpolating the change of the boundary data.
      void
      correct_by_interpolation(const dealii::Vector<double> &Y);

      std::unique_ptr<WinslowMinimiser> winslow;
    };
  } // namespace flow
} // namespace mbshell

#endif
