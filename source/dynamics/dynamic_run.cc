#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/core/timing.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/time/coupled_bubble.h>

#include "checkpoint_identity.h"
#include "run_scenes.h"
#include "settling_monitor.h"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    DynamicRun::DynamicRun(const DynamicParameters &parameters,
                           MPI_Comm                 comm,
                           const InitialShape      &initial)
      : prm(parameters)
      , comm(comm)
      , sc(parameters.physical)
      , curve(parameters.shell.n_elements)
    {
      // Before the outputs, which a resumed run continues, are opened.
      if (prm.output.resume && !std::filesystem::exists(checkpoint_file()))
        throw std::runtime_error("no checkpoint " + checkpoint_file() +
                                 " to resume from");
      // Until settled: the criterion first, so that it sees every state
      // (and holds the first place in the checkpoints).
      if (prm.forcing.until_settled)
        postprocessors.push_back(make_settling_monitor(*this));
      static_scene =
        std::make_unique<statics::StaticScene>(curve,
                                               sc,
                                               prm.shell_laws.laws(),
                                               prm.shape,
                                               prm.shell.n_quadrature,
                                               prm.contact);
      const double   eps0 = prm.forcing.initial_overpressure();
      const Model    m    = prm.resolved_model();
      Vector<double> q0;
      if (initial)
        q0 = initial(curve);
      else if (m == Model::coupled && eps0 != 0.)
        q0 = static_equilibrium(eps0);
      else
        q0 = static_scene->shape.q;
      z_cm0 = static_scene->model.centroid_z(q0);
      if (m == Model::reduced)
        {
          AssertThrow(!initial,
                      ExcMessage("the reduced model starts from a sphere"));
          model = std::make_unique<ReducedScene>(*this);
          return;
        }
      // The timing summary once, from the root (every rank times its share).
      timer_stream = std::make_unique<ConditionalOStream>(
        std::cout, is_root() && !prm.output.test_mode);
      timer   = std::make_unique<TimerOutput>(*timer_stream,
                                            prm.output.test_mode ?
                                                TimerOutput::never :
                                                TimerOutput::summary,
                                            TimerOutput::wall_times);
      coupled = std::make_unique<time::CoupledBubble>(static_scene->model,
                                                      prm.shape,
                                                      initial_gas_pressure(),
                                                      sc,
                                                      prm.forcing,
                                                      prm.mesh,
                                                      prm.flow,
                                                      limited_steps(),
                                                      q0,
                                                      comm);
      coupled->integrator().set_timer(timer.get());
      model = std::make_unique<CoupledScene>(*this, *coupled);
      if (is_root())
        std::cout
          << "coupled solver: "
          << coupled->integrator().navier_stokes().dof_handler().n_dofs()
          << " fluid unknowns + " << coupled->coupling().n_extra()
          << " shell unknowns" << std::endl;
    }

    DynamicRun::~DynamicRun() = default;

    Vector<double>
    DynamicRun::static_equilibrium(const double eps) const
    {
      Vector<double>     q(static_scene->shape.q);
      const unsigned int n =
        std::max(1, static_cast<int>(std::ceil(std::abs(eps) / 0.02)));
      for (unsigned int k = 1; k <= n; ++k)
        if (static_scene->problem.solve(q,
                                        eps * k / n,
                                        statics::NewtonSettings()) <= 0)
          throw SolverFailure(
            "no static equilibrium found on the way to the overpressure " +
            format(eps) + " (at eps = " + format(eps * k / n) + ")");
      return q;
    }

    time::CoupledBubble &
    DynamicRun::coupled_bubble() const
    {
      AssertThrow(coupled,
                  ExcMessage("this dynamic run uses the reduced model"));
      return *coupled;
    }

    reduced::SphericalBubble
    DynamicRun::reduced_model() const
    {
      return reduced::SphericalBubble(static_scene->material,
                                      sc.Re,
                                      sc.gamma,
                                      initial_gas_pressure());
    }

    time::StepControl
    DynamicRun::limited_steps() const
    {
      time::StepControl steps = prm.steps;
      if (!steps.breathing_mode_limit)
        return steps;
      const std::complex<double> lambda =
        reduced_model().breathing_mode(sc.P_st);
      const double limit =
        time::damping_step_limit(steps.order, lambda, steps.maximum);
      if (limit < steps.maximum)
        {
          if (is_root())
            std::cout << "time stepping: the steps are cut from "
                      << steps.maximum << " to " << limit << " (T/"
                      << std::lround(2. * numbers::PI / limit)
                      << "): with longer ones BDF" << steps.order
                      << " damps the breathing mode (f0 = "
                      << std::abs(lambda) * prm.physical.frequency_MHz
                      << " MHz, damping ratio "
                      << -lambda.real() / std::abs(lambda)
                      << ") at less than half its rate (Time stepping/"
                         "Breathing mode limit)"
                      << std::endl;
          steps.maximum = limit;
          steps.initial = std::min(steps.initial, limit);
        }
      return steps;
    }

    double
    DynamicRun::initial_gas_pressure() const
    {
      return static_scene->shape.initial_gas_pressure(sc.P_st,
                                                      1. / sc.We,
                                                      sc.gamma);
    }

    bool
    DynamicRun::is_root() const
    {
      return Utilities::MPI::this_mpi_process(comm) == 0;
    }

    double
    DynamicRun::time() const
    {
      return model->time();
    }

    Vector<double>
    DynamicRun::shape() const
    {
      return model->shape();
    }

    LiquidEnergy
    DynamicRun::liquid_energy() const
    {
      return model->liquid_energy();
    }

    postprocess::BubbleState
    DynamicRun::state() const
    {
      const Vector<double>     q = model->shape();
      postprocess::BubbleState s =
        postprocess::shape_state(static_scene->model, q, z_cm0);
      s.t   = model->time();
      s.P_G = model->gas_pressure(q);
      model->add_forces(s);
      return s;
    }

    void
    DynamicRun::add_postprocessor(std::unique_ptr<Postprocessor> p)
    {
      postprocessors.push_back(std::move(p));
    }

    void
    DynamicRun::add_standard_postprocessors()
    {
      const auto &listed = prm.postprocessors;
      for (const auto &entry : registered_postprocessors())
        if (std::find(listed.begin(), listed.end(), entry.name) !=
              listed.end() &&
            entry.wanted(*this))
          add_postprocessor(entry.create(*this));
    }

    std::string
    DynamicRun::checkpoint_file() const
    {
      return prm.output.directory + "/checkpoint.bin";
    }

    std::string
    DynamicRun::identity() const
    {
      return checkpoint_identity::identity_of(prm);
    }

    void
    DynamicRun::write_checkpoint()
    {
      const auto        scope       = timed_section(timer.get(), "checkpoint");
      const std::string scene_state = model->save();
      std::string       error;
      if (is_root())
        try
          {
            checkpoint::write_atomically(
              checkpoint_file(), [&](checkpoint::Out &archive) {
                const unsigned int ranks =
                  Utilities::MPI::n_mpi_processes(comm);
                const unsigned int n = postprocessors.size();
                archive << checkpoint_identity::format << identity() << ranks
                        << counters << scene_state << n;
                for (const auto &p : postprocessors)
                  p->save(archive);
              });
          }
        catch (const std::exception &e)
          {
            error = e.what();
          }
      error = Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw WriteFailure(error);
    }

    void
    DynamicRun::read_checkpoint()
    {
      checkpoint::read(checkpoint_file(), [&](checkpoint::In &archive) {
        std::string  scene_state;
        unsigned int n;
        checkpoint_identity::check_header(archive,
                                          checkpoint_file(),
                                          identity(),
                                          comm);
        archive >> counters >> scene_state >> n;
        model->load(scene_state);
        AssertThrow(n == postprocessors.size(),
                    ExcMessage("the checkpoint has the states of " +
                               std::to_string(n) + " outputs, this run " +
                               std::to_string(postprocessors.size())));
        for (const auto &p : postprocessors)
          p->load(archive);
      });
      if (is_root())
        {
          std::ostringstream line;
          line << "resuming from " << checkpoint_file()
               << " at t = " << std::setprecision(6) << model->time() << " ("
               << model->time() * sc.time * 1e6 << " us, step "
               << counters.n_steps << ")";
          std::cout << line.str() << std::endl;
        }
    }

    void
    DynamicRun::run()
    {
      const double t_end    = prm.forcing.end_time();
      const double interval = 2. * numbers::PI * prm.output_interval;
      const double checkpoint_interval =
        2. * numbers::PI * prm.checkpoint_interval;
      auto notify = [&](const time::StepReport *report) {
        const auto scope = timed_section(timer.get(), "output");
        model->check_state();
        postprocess::BubbleState s = state();
        if (report)
          {
            s.dt              = report->dt;
            s.newton_its      = report->newton_iterations;
            s.linear_its      = report->linear_iterations;
            s.min_det         = report->min_jacobian_ratio;
            s.volume_mismatch = report->volume_mismatch;
          }
        for (const auto &p : postprocessors)
          p->step(s);
        // The coupled steps do not land on the output times: the first
        // state at or after one is written.
        if (s.t >= counters.n_output * interval - 1e-9 * interval ||
            s.t >= t_end)
          {
            for (const auto &p : postprocessors)
              p->output(s, counters.n_output);
            ++counters.n_output;
          }
      };
      auto checkpoint_now = [&]() {
        if (checkpoint_interval <= 0.)
          return;
        // The checkpoint records its own time (format 4).
        counters.last_checkpoint = model->time();
        write_checkpoint();
        while (counters.next_checkpoint <=
               model->time() + 1e-9 * checkpoint_interval)
          counters.next_checkpoint += checkpoint_interval;
      };
      if (prm.output.resume)
        read_checkpoint();
      else
        {
          counters                 = Counters();
          counters.next_checkpoint = checkpoint_interval;
          notify(nullptr);
        }
      // A postprocessor's termination criterion ends the time loop by
      // this exception, after the step and the postprocessors' view of it.
      struct Finished
      {
      };
      auto finished = [&]() {
        return std::any_of(postprocessors.begin(),
                           postprocessors.end(),
                           [](const auto &p) { return p->finished(); });
      };
      const checkpoint::StopRequestHandler stop_requests;
      try
        {
          // A resumed run that had already finished takes no more steps.
          if (!finished())
            model->advance(
              t_end,
              [&]() { return counters.n_output * interval; },
              [&](const time::StepReport &r) {
                ++counters.n_steps;
                counters.n_rejected += r.rejections;
                notify(&r);
                // Every rank stops after the same step.
                const int signal =
                  Utilities::MPI::max(checkpoint::StopRequestHandler::signal(),
                                      comm);
                if (signal != 0 ||
                    model->time() >=
                      counters.next_checkpoint - 1e-9 * checkpoint_interval)
                  checkpoint_now();
                if (signal != 0)
                  {
                    std::ostringstream what;
                    what << "stopped by signal " << signal
                         << " at t = " << std::setprecision(6) << model->time()
                         << " (" << model->time() * sc.time * 1e6
                         << " us) after step " << counters.n_steps << "; "
                         << (checkpoint_interval > 0. ?
                               "the checkpoint " + checkpoint_file() +
                                 " holds this state: continue with --resume" :
                               std::string("no checkpoint (Output/Checkpoint "
                                           "interval in periods = 0)"));
                    throw checkpoint::Interrupted(signal, what.str());
                  }
                if (finished())
                  throw Finished();
              });
        }
      catch (const Finished &)
        {
        }
      if (counters.last_checkpoint < model->time())
        checkpoint_now();
      for (const auto &p : postprocessors)
        p->finish();
      if (is_root())
        std::cout << model->summary(counters.n_steps, counters.n_rejected)
                  << std::endl;
    }
  } // namespace dynamics
} // namespace mbshell
