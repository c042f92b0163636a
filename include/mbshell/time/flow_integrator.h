#ifndef mbshell_time_flow_integrator_h
#define mbshell_time_flow_integrator_h

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <mbshell/flow/boundary_motion.h>
#include <mbshell/flow/far_field.h>
#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/navier_stokes.h>
#include <mbshell/time/bdf.h>

#include <boost/serialization/vector.hpp>

#include <functional>
#include <memory>
#include <string>

namespace mbshell
{
  namespace time
  {
    /// One accepted step, for observers.
    struct StepReport
    {
      double       t = 0., dt = 0., error = 0.;
      unsigned int newton_iterations = 0, linear_iterations = 0, rejections = 0;
      unsigned int order        = 0; // of the BDF formula used
      double min_jacobian_ratio = 1., volume = 0., far_field_pressure = 0.;
      /// |V_mesh - V_shell| / V_shell of the accepted state, the liquid
      /// mesh's enclosed volume against the shell's (0 without a shell).
      double volume_mismatch = 0.;
      /// Why the last try of the step threw a solver failure: the mesh
      /// could not follow the boundary, or a factorisation of the flow
      /// failed (empty when Newton did not converge or the error estimate
      /// rejected the step).
      std::string solver_failure;
    };

    /**
     * The liquid around a bubble whose boundary either moves as prescribed
     * or follows the coupling unknowns (the shell of the coupled bubble), on
     * a triangulation the caller owns (centred at the origin; its outer
     * radius sets the far-field correction):
     * variable-step BDF of the StepControl's order (ramping up from BDF1
     * over the first steps) for the velocity and the mesh, the mesh first
     * (from the boundary position at t_{n+1}), then
     * Newton for the flow on the new mesh (a following boundary moves the
     * mesh again before every Newton assembly); a step is rejected and halved
     * when Newton fails, and, if adaptive, when the local error estimate
     * (the predictor-corrector difference of the positions) exceeds the
     * tolerance. A run stops with a diagnosis when the step falls below
     * the minimum or a cell would fold (min det(dx/dX) below the threshold).
     */
    class FlowIntegrator
    {
    public:
      /// A prescribed boundary motion.
      FlowIntegrator(
        const dealii::parallel::distributed::Triangulation<2> &tria,
        const flow::FlowParameters                            &flow_parameters,
        const StepControl                                     &step_control,
        const flow::PrescribedMotion                          &motion,
        const std::function<double(double)>                   &P_inf);
      /// A boundary that follows the coupling unknowns, starting at Y0.
      FlowIntegrator(
        const dealii::parallel::distributed::Triangulation<2> &tria,
        const flow::FlowParameters                            &flow_parameters,
        const StepControl                                     &step_control,
        const flow::SolutionFollowingMotion                   &motion,
        const flow::InterfaceCoupling                         &coupling,
        const dealii::Vector<double>                          &Y0,
        const std::function<double(double)>                   &P_inf);
      ~FlowIntegrator();

      /// Initial velocity (components u_x, u_z; the pressure is ignored).
      void
      set_initial_velocity(const dealii::Function<2> &u0);

      /// Prescribe the velocity on the outer sphere (its time is set to each
      /// step's) instead of the traction condition; nullptr to undo.
      void
      set_far_field_velocity(dealii::Function<2> *u_far,
                             const bool           inflow_only = false)
      {
        far_field_velocity    = u_far;
        far_field_inflow_only = inflow_only;
      }

      /// Time the parts of a step (mesh motion, flow assembly, flow linear
      /// solve) in this TimerOutput.
      void
      set_timer(dealii::TimerOutput *t)
      {
        timer = t;
        ns->set_timer(t);
      }

      /// Advance to t_end.
      void
      run(const double                                   t_end,
          const std::function<void(const StepReport &)> &observer);

      /// Everything the next steps depend on: the time levels, the flow,
      /// shell and mesh levels of the BDF formula and the predictor, the
      /// volumes of the far-field correction, the step control's state.
      struct Checkpoint
      {
        std::vector<double>                 times, volumes;
        std::vector<dealii::Vector<double>> u, d;
        dealii::Vector<double>              mesh_velocity, shape_iterate;
        double                              dt_next     = 0.;
        unsigned int                        steps_taken = 0;

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &times &volumes &u &d &mesh_velocity &shape_iterate &dt_next
            &steps_taken;
        }
      };
      /// Collective; the vectors are gathered on rank 0 only.
      Checkpoint
      checkpoint() const;
      /// Every rank, from the whole vectors of a run on as many ranks (the
      /// same mesh partition and numbering).
      void
      restore(const Checkpoint &c);

      double
      time() const
      {
        return history.current();
      }
      const flow::AxisymmetricNavierStokes &
      navier_stokes() const
      {
        return *ns;
      }
      const flow::MeshMotion &
      mesh_motion() const
      {
        return *mesh;
      }
      const dealii::TrilinosWrappers::MPI::Vector &
      solution() const
      {
        return u.front();
      }
      /// The step data of the last accepted step (for forces).
      const flow::FlowStepData &
      last_step_data() const
      {
        return step_data;
      }
      const dealii::parallel::distributed::Triangulation<2> &
      triangulation() const
      {
        return tria;
      }
      double
      minimum_jacobian_ratio_allowed() const
      {
        return 0.05;
      }
      /// Newton iterates whose mesh correction (Mesh motion solves = once
      /// per step) would have folded a cell, so that the mesh was solved
      /// for them instead (since construction or restore).
      unsigned int
      folded_corrections_resolved() const
      {
        return folded_corrections;
      }

    private:
      FlowIntegrator(
        const dealii::parallel::distributed::Triangulation<2> &tria,
        const flow::FlowParameters                            &flow_parameters,
        const StepControl                                     &step_control,
        const flow::PrescribedMotion                          *prescribed,
        const flow::SolutionFollowingMotion                   *following,
        const flow::InterfaceCoupling                         *coupling,
        const dealii::Vector<double>                          &Y0,
        const std::function<double(double)>                   &P_inf);
      /// The mesh at t1 for the boundary: prescribed at t1, or where the
      /// current shape iterate puts it (solved, or as a correction of the
      /// current mesh: MeshMotion::correct).
      void
      move_mesh(const double t1, const bool correction = false);
      bool
      try_step(const double dt, StepReport &report);
      /// Mesh at t1 from the boundary, mesh velocity, far-field pressure and
      /// the step data for the BDF weights a.
      void
      update_geometry(const double               t1,
                      const std::vector<double> &a,
                      StepReport                &report,
                      const bool                 correction);

      /// The mesh's enclosed volume, or the coupled shell's.
      double
      bubble_volume() const;

      const dealii::parallel::distributed::Triangulation<2> &tria;
      const flow::PrescribedMotion                          *prescribed;
      const flow::SolutionFollowingMotion                   *following;
      const flow::InterfaceCoupling                         *coupling;
      /// The coupling unknowns the boundary currently follows (the Newton
      /// iterate during a step).
      dealii::Vector<double>                             shape_iterate;
      const StepControl                                  control;
      const std::function<double(double)>                P_inf;
      const flow::FarField                               far_field;
      const flow::MeshSolves                             mesh_solves;
      std::unique_ptr<flow::MeshMotion>                  mesh;
      std::unique_ptr<flow::AxisymmetricNavierStokes>    ns;
      TimeHistory                                        history;
      std::vector<dealii::TrilinosWrappers::MPI::Vector> u, d; // newest first
      std::vector<double>                   volumes;           // newest first
      dealii::TrilinosWrappers::MPI::Vector mesh_velocity;
      flow::FlowStepData                    step_data;
      double                                dt_next;
      unsigned int                          steps_taken           = 0;
      unsigned int                          folded_corrections    = 0;
      dealii::Function<2>                  *far_field_velocity    = nullptr;
      dealii::TimerOutput                  *timer                 = nullptr;
      bool                                  far_field_inflow_only = false;
    };
  } // namespace time
} // namespace mbshell

#endif
