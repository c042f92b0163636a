#ifndef mbshell_dynamics_run_scenes_h
#define mbshell_dynamics_run_scenes_h

// The two models a DynamicRun advances, behind one interface: the reduced
// spherical model and the coupled flow-shell bubble. Included by
// dynamic_run.cc only (the classes are DynamicRun's).

#include <deal.II/base/timer.h>

#include <mbshell/core/checkpoint.h>
#include <mbshell/core/exceptions.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/shell/self_contact.h>
#include <mbshell/time/coupled_bubble.h>

#include <functional>
#include <sstream>
#include <string>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    /// The model a run advances, behind one interface.
    class DynamicRun::Scene
    {
    public:
      virtual ~Scene() = default;
      virtual double
      time() const = 0;
      virtual Vector<double>
      shape() const = 0;
      /// P_G of the shell coefficients q (those of shape()).
      virtual double
      gas_pressure(const Vector<double> &q) const = 0;
      virtual LiquidEnergy
      liquid_energy() const = 0;
      /// F_P, F_V of the last step (none before the first).
      virtual void
      add_forces(postprocess::BubbleState &) const
      {
      }
      /// Throws SolverFailure if the state now is no result of the model
      /// (before the postprocessors see it).
      virtual void
      check_state() const
      {
      }
      /// Steps to t_end; a step never passes next_stop() if the model can
      /// land on it (the reduced model lands on the output times).
      virtual void
      advance(
        const double                                         t_end,
        const std::function<double()>                       &next_stop,
        const std::function<void(const time::StepReport &)> &observer) = 0;
      /// The closing line of the run.
      virtual std::string
      summary(const unsigned int n_steps,
              const unsigned int n_rejected) const = 0;
      /// The state the next steps depend on (collective; the string on
      /// rank 0), and back (every rank).
      virtual std::string
      save() const = 0;
      virtual void
      load(const std::string &state) = 0;
    };

    namespace
    {
      template <class T>
      std::string
      to_archive(const T &object)
      {
        std::ostringstream text;
        checkpoint::Out    archive(text);
        archive << object;
        return text.str();
      }

      template <class T>
      void
      from_archive(const std::string &state, T &object)
      {
        std::istringstream text(state);
        checkpoint::In     archive(text);
        archive >> object;
      }
    } // namespace

    /// The spherical Rayleigh-Plesset model; the shell curve is R q_ref.
    class DynamicRun::ReducedScene : public DynamicRun::Scene
    {
    public:
      ReducedScene(const DynamicRun &run)
        : bubble(run.reduced_model())
        , q_ref(run.scene().shape.q)
        , integrator(bubble,
                     run.prm.forcing,
                     run.sc.P_st,
                     initial_state(bubble, run),
                     run.prm.reduced_tolerance)
        , R0_um(run.prm.physical.R0_um)
      {
      }
      double
      time() const override
      {
        return integrator.state().t;
      }
      Vector<double>
      shape() const override
      {
        Vector<double> q(q_ref);
        q *= integrator.state().R; // the discrete sphere of radius R
        return q;
      }
      double
      gas_pressure(const Vector<double> &) const override
      {
        return bubble.gas_pressure(integrator.state().R);
      }
      /// The radial potential flow of the whole liquid: kinetic energy
      /// 2 pi R^3 R'^2, dissipation 16 pi R R'^2 / Re.
      LiquidEnergy
      liquid_energy() const override
      {
        const auto  &y = integrator.state();
        LiquidEnergy e;
        e.kinetic = 2. * numbers::PI * y.R * y.R * y.R * y.Rdot * y.Rdot;
        e.dissipation_rate =
          16. * numbers::PI * y.R * y.Rdot * y.Rdot / bubble.reynolds();
        return e;
      }
      void
      advance(
        const double                                         t_end,
        const std::function<double()>                       &next_stop,
        const std::function<void(const time::StepReport &)> &observer) override
      {
        while (integrator.state().t < t_end)
          {
            time::StepReport r;
            r.dt = integrator.step(std::min(t_end, next_stop()));
            r.t  = integrator.state().t;
            observer(r);
          }
      }
      std::string
      summary(const unsigned int, const unsigned int) const override
      {
        std::ostringstream s;
        s << "reduced model: " << integrator.n_steps()
          << " steps, final R = " << integrator.state().R * R0_um << " um";
        return s.str();
      }
      std::string
      save() const override
      {
        return to_archive(integrator);
      }
      void
      load(const std::string &state) override
      {
        from_archive(state, integrator);
      }

    private:
      static reduced::RadialState
      initial_state(const reduced::SphericalBubble &bubble,
                    const DynamicRun               &run)
      {
        reduced::RadialState start;
        if (run.prm.forcing.initial_overpressure() != 0.)
          start.R = bubble.equilibrium_radius(
            run.sc.P_st * (1. + run.prm.forcing.initial_overpressure()));
        return start;
      }

      const reduced::SphericalBubble bubble;
      const Vector<double>           q_ref;
      reduced::RadialIntegrator      integrator;
      const double                   R0_um;
    };

    /// The coupled flow-shell solver.
    class DynamicRun::CoupledScene : public DynamicRun::Scene
    {
    public:
      CoupledScene(const DynamicRun &run, time::CoupledBubble &bubble)
        : run(run)
        , bubble(bubble)
      {
      }
      double
      time() const override
      {
        return bubble.integrator().time();
      }
      Vector<double>
      shape() const override
      {
        return bubble.shape();
      }
      double
      gas_pressure(const Vector<double> &q) const override
      {
        return bubble.coupling().gas_pressure(q);
      }
      void
      add_forces(postprocess::BubbleState &s) const override
      {
        if (!stepped)
          return;
        const auto &solver = bubble.integrator();
        const auto  forces = flow::interface_integrals(solver.navier_stokes(),
                                                      solver.last_step_data(),
                                                      solver.solution());
        s.F_P              = forces.F_P;
        s.F_V              = forces.F_V;
      }
      /// The flow on the mesh, and beyond R_inf, if the far field carries
      /// the potential-flow correction, the source flow of the volume flux
      /// Q: kinetic energy Q^2 / (8 pi R_inf), whose rate is the
      /// correction's work on the mesh's outer sphere.
      LiquidEnergy
      liquid_energy() const override
      {
        const auto &solver = bubble.integrator();
        const auto  e =
          flow::liquid_energy(solver.navier_stokes(), solver.solution());
        LiquidEnergy result;
        result.kinetic          = e.kinetic;
        result.dissipation_rate = e.dissipation_rate;
        if (run.prm.flow.far_field ==
            flow::FarFieldCondition::potential_correction)
          result.kinetic +=
            e.Q * e.Q / (8. * numbers::PI * run.prm.mesh.outer_radius);
        return result;
      }
      /// Without a contact law (Contact/Self-contact = stop) a shell that
      /// touches itself is no result; with the barrier a crossing would be
      /// its failure.
      void
      check_state() const override
      {
        const std::string contact =
          shell::self_contact(run.curve, bubble.shape());
        if (contact.empty())
          return;
        const std::string what = "shell self-contact at t = " + format(time()) +
                                 " (" + format(time() * run.sc.time * 1e6) +
                                 " us): " + contact;
        if (run.prm.contact.mode == shell::ContactParameters::Mode::barrier)
          throw SolverFailure(what + " (through the contact barrier)");
        throw SelfContactStop(what);
      }
      void
      advance(
        const double t_end,
        const std::function<double()> &,
        const std::function<void(const time::StepReport &)> &observer) override
      {
        bubble.integrator().run(t_end, [&](const time::StepReport &r) {
          stepped = true;
          newton_iterations += r.newton_iterations;
          linear_iterations += r.linear_iterations;
          observer(r);
        });
      }
      std::string
      summary(const unsigned int n_steps,
              const unsigned int n_rejected) const override
      {
        const auto        &model = run.scene().model;
        std::ostringstream s;
        s << "coupled solver: " << n_steps << " steps (" << n_rejected
          << " rejected), final V/V0 = "
          << model.volume(bubble.shape()) / model.reference_volume();
        if (!run.prm.output.test_mode)
          {
            // The work behind the wall time (not in golden outputs).
            const auto &mesh = bubble.integrator().mesh_motion();
            s << "\nwork: " << newton_iterations << " Newton and "
              << linear_iterations << " linear iterations, "
              << bubble.integrator().navier_stokes().factorisations()
              << " factorisations; mesh: " << mesh.solves() << " solves ("
              << mesh.newton_iterations() << " Winslow Newton iterations, "
              << mesh.factorisations() << " factorisations), "
              << mesh.corrections() << " corrections ("
              << bubble.integrator().folded_corrections_resolved()
              << " that would fold a cell solved instead)";
          }
        return s.str();
      }
      std::string
      save() const override
      {
        const auto state = bubble.integrator().checkpoint();
        return run.is_root() ? to_archive(state) : std::string();
      }
      void
      load(const std::string &text) override
      {
        time::FlowIntegrator::Checkpoint state;
        from_archive(text, state);
        bubble.integrator().restore(state);
      }

    private:
      const DynamicRun    &run;
      time::CoupledBubble &bubble;
      bool                 stepped           = false;
      unsigned long        newton_iterations = 0, linear_iterations = 0;
    };
  } // namespace dynamics
} // namespace mbshell

#endif
