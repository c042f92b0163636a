#ifndef mbshell_dynamics_dynamic_run_h
#define mbshell_dynamics_dynamic_run_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>

#include <mbshell/dynamics/dynamic_parameters.h>
#include <mbshell/dynamics/postprocessor.h>
#include <mbshell/reduced/spherical_bubble.h>
#include <mbshell/shell/bspline_curve.h>
#include <mbshell/statics/static_scene.h>

#include <functional>
#include <memory>
#include <vector>

namespace dealii
{
  class TimerOutput;
}

namespace mbshell
{
  namespace time
  {
    class CoupledBubble;
  }

  namespace dynamics
  {
    /// Initial shell coefficients on a curve, replacing the run's own
    /// initial state (a test's perturbed shape).
    using InitialShape =
      std::function<dealii::Vector<double>(const shell::BSplineCurve &)>;

    /// The liquid's kinetic energy (with the potential flow beyond the
    /// mesh, where the far field carries its correction) and its viscous
    /// dissipation rate, dimensionless.
    struct LiquidEnergy
    {
      double kinetic = 0., dissipation_rate = 0.;
    };

    /**
     * One dynamic run, built from its parameters: the scene (the reduced
     * spherical model for a perfect sphere, or the coupled flow-shell
     * solver, and only what that model needs), the initial state (the
     * stress-free shape at rest, or the static equilibrium at Forcing/
     * Initial eps), and the time loop to the end of the forcing, which
     * feeds the postprocessors. Both models give the postprocessors the
     * same states (postprocess::BubbleState), so a reduced and a coupled
     * run write the same files; the coupled one adds the flow fields.
     */
    class DynamicRun
    {
    public:
      DynamicRun(const DynamicParameters &parameters,
                 MPI_Comm                 comm,
                 const InitialShape      &initial_shape = {});
      ~DynamicRun();

      void
      add_postprocessor(std::unique_ptr<Postprocessor> p);
      /// The outputs of mbshell-dynamics in Output/Directory:
      /// timeseries.csv, periods.csv, shell curves (VTU + PVD), flow fields
      /// (PVTU + PVD, coupled only) and the progress line.
      void
      add_standard_postprocessors();

      /// Advance to the end of the forcing (from the checkpoint if
      /// Output/resume), writing checkpoints at their interval and at the
      /// end; a solver failure throws SolverFailure after the
      /// postprocessors have seen every accepted step, SIGINT/SIGTERM
      /// checkpoint::Interrupted after the step and its checkpoint.
      void
      run();
      /// Output/Directory/checkpoint.bin.
      std::string
      checkpoint_file() const;

      const DynamicParameters &
      parameters() const
      {
        return prm;
      }
      const Scales &
      scales() const
      {
        return sc;
      }
      /// The shell of the scene: material, reference shape, model.
      const statics::StaticScene &
      scene() const
      {
        return *static_scene;
      }
      bool
      is_coupled() const
      {
        return coupled != nullptr;
      }
      /// The coupled bubble (throws for the reduced model).
      time::CoupledBubble &
      coupled_bubble() const;
      /// The reduced model of the same sphere (same laws and gas).
      reduced::SphericalBubble
      reduced_model() const;
      /// P_G at the reference shape (mass balance with the reference
      /// sphere).
      double
      initial_gas_pressure() const;
      /// The static equilibrium of the scene's shell at the far-field
      /// overpressure eps, reached from the reference shape in load steps of
      /// 0.02 (the branch that starts at the stress-free state).
      dealii::Vector<double>
      static_equilibrium(const double eps) const;
      /// The model's time now.
      double
      time() const;
      /// The shell coefficients now.
      dealii::Vector<double>
      shape() const;
      /// The state now (time, shape, gas pressure and, after a coupled
      /// step, the forces).
      postprocess::BubbleState
      state() const;
      /// The liquid's energy now: of the flow on the mesh (coupled), of
      /// the radial potential flow (reduced).
      LiquidEnergy
      liquid_energy() const;
      bool
      is_root() const;

    private:
      /// The Time stepping parameters with the steps cut by
      /// time::damping_step_limit for the breathing mode of the reduced
      /// model, if Breathing mode limit is set (the root says so).
      time::StepControl
      limited_steps() const;

      friend bool
      check_resumable(const DynamicParameters &p, MPI_Comm comm);
      /// The run's position, kept in its checkpoints.
      struct Counters
      {
        unsigned int n_output = 0, n_steps = 0, n_rejected = 0;
        double       next_checkpoint = 0., last_checkpoint = -1.;

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &n_output &n_steps &n_rejected &next_checkpoint &last_checkpoint;
        }
      };
      /// Collective; rank 0 writes.
      void
      write_checkpoint();
      void
      read_checkpoint();
      /// The parameters a resumed run must share with its checkpoint: all
      /// but the duration, the checkpoint interval, the directory and the
      /// test mode.
      std::string
      identity() const;

      class Scene;
      class ReducedScene;
      class CoupledScene;

      const DynamicParameters                     prm;
      const MPI_Comm                              comm;
      const Scales                                sc;
      const shell::BSplineCurve                   curve;
      std::unique_ptr<statics::StaticScene>       static_scene;
      double                                      z_cm0 = 0.;
      std::unique_ptr<dealii::ConditionalOStream> timer_stream;
      std::unique_ptr<dealii::TimerOutput>        timer;
      std::unique_ptr<time::CoupledBubble>        coupled;
      std::unique_ptr<Scene>                      model;
      std::vector<std::unique_ptr<Postprocessor>> postprocessors;
      Counters                                    counters;
    };

    /**
     * Throws, with the reason, if a run of @p p cannot resume from the
     * checkpoint in its output directory: none there, another format,
     * other parameters, another number of ranks, a Duration that ends
     * before the checkpoint (doc/checkpoints.md). A program calls it
     * before it writes anything, so that a refused resume leaves the
     * directory as it was. Returns whether the checkpoint is at the end of
     * the Duration (nothing left to run; false when its format does not
     * record its time).
     */
    bool
    check_resumable(const DynamicParameters &p, MPI_Comm comm);
  } // namespace dynamics
} // namespace mbshell

#endif
