#ifndef mbshell_time_flow_integrator_h
#define mbshell_time_flow_integrator_h

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/navier_stokes.h>
#include <mbshell/flow/shell_coupling.h>
#include <mbshell/time/bdf.h>

#include <functional>
#include <memory>

namespace mbshell
{
  namespace time
  {
    /// A prescribed motion of the bubble boundary.
    class BoundaryMotion
    {
    public:
      virtual ~BoundaryMotion() = default;
      /// Displacement at time t of the interface point whose reference
      /// position is X (on the unit sphere).
      virtual dealii::Tensor<1, 2>
      displacement(const dealii::Point<2> &X, const double t) const = 0;
      /// Rigid translation of the whole mesh along z (the mesh follows the
      /// bubble; the outer sphere moves with it).
      virtual double
      shift(const double /*t*/) const
      {
        return 0.;
      }
      /// A boundary that is part of the solution (the coupled shell) takes
      /// its position from the newest coupling unknowns; a prescribed motion
      /// does not.
      virtual bool
      follows_solution() const
      {
        return false;
      }
      virtual void
      set_shape(const dealii::Vector<double> & /*Y*/) const
      {
      }
      /// The coupling unknowns the boundary currently follows.
      virtual const dealii::Vector<double> *
      shape() const
      {
        return nullptr;
      }
    };

    /**
     * The boundary of the coupled bubble: the shell curve of the newest
     * iterate (the reference mesh's interface node at angle theta sits at
     * the material point xi(theta)), and the mesh translated with the
     * volume centroid so that the bubble can swim many radii.
     */
    class ShellMotion : public BoundaryMotion
    {
    public:
      ShellMotion(const flow::ShellCoupling    &coupling,
                  const dealii::Vector<double> &q0)
        : coupling(coupling)
        , q(q0)
        , z0(coupling.shell().centroid_z(q0))
      {
      }
      dealii::Tensor<1, 2>
      displacement(const dealii::Point<2> &X, const double) const override
      {
        return coupling.interface_displacement(q, X);
      }
      double
      shift(const double) const override
      {
        return coupling.shell().centroid_z(q) - z0;
      }
      bool
      follows_solution() const override
      {
        return true;
      }
      void
      set_shape(const dealii::Vector<double> &Y) const override
      {
        q = Y;
      }
      const dealii::Vector<double> *
      shape() const override
      {
        return &q;
      }

    private:
      const flow::ShellCoupling     &coupling;
      mutable dealii::Vector<double> q; // the iterate, set by the integrator
      const double                   z0;
    };

    /// One accepted step, for observers.
    struct StepReport
    {
      double       t = 0., dt = 0., error = 0.;
      unsigned int newton_iterations = 0, linear_iterations = 0, rejections = 0;
      double min_jacobian_ratio = 1., volume = 0., far_field_pressure = 0.;
    };

    /**
     * The liquid around a bubble whose boundary either moves as prescribed
     * or follows the coupling unknowns (the shell of the coupled bubble):
     * variable-step BDF2 (BDF1 for the first step) for the velocity and the
     * mesh, the mesh first (from the boundary position at t_{n+1}), then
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
      FlowIntegrator(const flow::ExteriorMeshParameters  &mesh_parameters,
                     const flow::FlowParameters          &flow_parameters,
                     const StepControl                   &step_control,
                     const BoundaryMotion                &motion,
                     const std::function<double(double)> &P_inf,
                     MPI_Comm                             comm,
                     const flow::InterfaceCoupling       *coupling = nullptr);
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
        return *tria;
      }
      double
      minimum_jacobian_ratio_allowed() const
      {
        return 0.05;
      }

    private:
      bool
      try_step(const double dt, StepReport &report);
      /// Mesh at t1 from the boundary, mesh velocity, far-field pressure and
      /// the step data for the BDF weights a.
      void
      update_geometry(const double               t1,
                      const std::vector<double> &a,
                      StepReport                &report);

      /// The mesh's enclosed volume, or the coupled shell's.
      double
      bubble_volume() const;

      const flow::ExteriorMeshParameters  mesh_parameters;
      const flow::InterfaceCoupling      *coupling;
      const StepControl                   control;
      const BoundaryMotion               &motion;
      const std::function<double(double)> P_inf;
      std::unique_ptr<dealii::parallel::distributed::Triangulation<2>> tria;
      std::unique_ptr<flow::MeshMotion>                                mesh;
      std::unique_ptr<flow::AxisymmetricNavierStokes>                  ns;
      TimeHistory                                                      history;
      std::vector<dealii::TrilinosWrappers::MPI::Vector> u, d; // newest first
      std::vector<double>                   volumes;           // newest first
      dealii::TrilinosWrappers::MPI::Vector mesh_velocity;
      flow::FlowStepData                    step_data;
      double                                dt_next;
      dealii::Function<2>                  *far_field_velocity    = nullptr;
      dealii::TimerOutput                  *timer                 = nullptr;
      bool                                  far_field_inflow_only = false;
    };
  } // namespace time
} // namespace mbshell

#endif
