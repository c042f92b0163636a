// energy.csv: the energy budget of a run, one row per forcing period
// (doc/dynamics-outputs.md, "Energy budget").

#include <mbshell/core/checkpoint.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessor.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <cmath>
#include <cstdint>
#include <memory>

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /**
       * Over each forcing period [t_a, t_b] (from the state that ends one
       * period to the state that ends the next):
       *   W = -int P_inf dV  (the far-field pressure's work: the liquid
       *       carries only the disturbance of P_inf, which acts on the
       *       shell's own volume, doc/coupling.md "Pressure gauge"),
       * against the changes of the liquid's kinetic energy, of the shell's
       * membrane, bending, surface and contact energies and of the gas
       * energy P_G V / (gamma - 1) (whose change is -int P_G dV), and the
       * dissipation in the liquid and in the shell's viscosity. The
       * residual W - (changes + dissipation) is what the discrete
       * equations leave of the continuum's balance.
       *
       * Between two states: W by the trapezoidal rule in P_inf over dV,
       * the liquid's dissipation by the trapezoidal rule in t, the shell's
       * at the midpoint (the shape halfway, the rate the difference
       * quotient): all second order in the step.
       */
      class EnergyBudget : public Postprocessor
      {
      public:
        explicit EnergyBudget(const DynamicRun &run)
          : run(run)
        {
          if (run.is_root())
            table = std::make_unique<CsvTable>(
              run.parameters().output.directory + "/energy.csv",
              "period,t_start_us,t_end_us,work_far_field_J,d_kinetic_J,"
              "d_membrane_J,d_bending_J,d_surface_J,d_contact_J,d_gas_J,"
              "dissipation_liquid_J,dissipation_shell_J,residual_J,"
              "residual_over_work",
              run.parameters().output.resume);
        }

        void
        step(const postprocess::BubbleState &s) override
        {
          const auto   &model = run.scene().model;
          Level         now;
          const auto    q      = run.shape();
          const auto    liquid = run.liquid_energy(); // collective
          const Scales &sc     = run.scales();
          now.t                = s.t;
          now.q                = q;
          now.V                = model.volume(q);
          now.P_inf = run.parameters().forcing.far_field_pressure(s.t, sc.P_st);
          now.dissipation_rate = liquid.dissipation_rate;
          if (!started)
            {
              start_period(now, liquid.kinetic, s.P_G);
              started = true;
            }
          else if (now.t > last.t)
            {
              const double dt = now.t - last.t;
              work -= 0.5 * (last.P_inf + now.P_inf) * (now.V - last.V);
              dissipation_liquid +=
                0.5 * (last.dissipation_rate + now.dissipation_rate) * dt;
              dealii::Vector<double> q_mid(now.q), q_dot(now.q), R(now.q);
              q_mid += last.q;
              q_mid *= 0.5;
              q_dot -= last.q;
              q_dot /= dt;
              model.viscous_residual(q_mid, q_dot, R, nullptr, nullptr);
              dissipation_shell += (q_dot * R) * dt;
            }
          last                    = now;
          const double period_end = 2. * dealii::numbers::PI * period;
          if (now.t >= period_end * (1. - 1e-9) && now.t > t_start)
            {
              write_row(now, liquid.kinetic, s.P_G);
              ++period;
              start_period(now, liquid.kinetic, s.P_G);
            }
        }

        void
        save(checkpoint::Out &archive) const override
        {
          const std::uintmax_t rows = table->position();
          archive << rows << started << period << t_start << E_start.membrane
                  << E_start.bending << E_start.surface << E_start.contact
                  << kinetic_start << gas_start << work << dissipation_liquid
                  << dissipation_shell << last.t << last.q << last.V
                  << last.P_inf << last.dissipation_rate;
        }
        void
        load(checkpoint::In &archive) override
        {
          std::uintmax_t rows;
          archive >> rows >> started >> period >> t_start >> E_start.membrane >>
            E_start.bending >> E_start.surface >> E_start.contact >>
            kinetic_start >> gas_start >> work >> dissipation_liquid >>
            dissipation_shell >> last.t >> last.q >> last.V >> last.P_inf >>
            last.dissipation_rate;
          if (table)
            table->truncate(rows);
        }

      private:
        /// What the next interval needs of a state.
        struct Level
        {
          double                 t = 0., V = 0., P_inf = 0.;
          double                 dissipation_rate = 0.;
          dealii::Vector<double> q;
        };

        double
        gas_energy(const double P_G, const double V) const
        {
          return P_G * V / (run.scales().gamma - 1.);
        }

        void
        start_period(const Level &now, const double kinetic, const double P_G)
        {
          t_start            = now.t;
          E_start            = run.scene().model.stored_energy(now.q);
          kinetic_start      = kinetic;
          gas_start          = gas_energy(P_G, now.V);
          work               = 0.;
          dissipation_liquid = 0.;
          dissipation_shell  = 0.;
        }

        void
        write_row(const Level &now, const double kinetic, const double P_G)
        {
          if (!table)
            return;
          const auto   E         = run.scene().model.stored_energy(now.q);
          const double d_kinetic = kinetic - kinetic_start;
          const double d_gas     = gas_energy(P_G, now.V) - gas_start;
          const double residual =
            work - (d_kinetic + (E.total() - E_start.total()) + d_gas +
                    dissipation_liquid + dissipation_shell);
          const Scales &sc = run.scales();
          const double  J  = sc.pressure * std::pow(sc.length, 3);
          const double  us = sc.time * 1e6;
          table->row() << period << ',' << t_start * us << ',' << now.t * us
                       << ',' << work * J << ',' << d_kinetic * J << ','
                       << (E.membrane - E_start.membrane) * J << ','
                       << (E.bending - E_start.bending) * J << ','
                       << (E.surface - E_start.surface) * J << ','
                       << (E.contact - E_start.contact) * J << ',' << d_gas * J
                       << ',' << dissipation_liquid * J << ','
                       << dissipation_shell * J << ',' << residual * J << ','
                       << residual / work << '\n';
          table->end_row();
        }

        const DynamicRun         &run;
        std::unique_ptr<CsvTable> table;
        bool                      started = false;
        unsigned int              period  = 1;
        double                    t_start = 0.;
        shell::StoredEnergy       E_start;
        double                    kinetic_start = 0., gas_start = 0.;
        double work = 0., dissipation_liquid = 0., dissipation_shell = 0.;
        Level  last;
      };
    } // namespace

    MBSHELL_REGISTER_POSTPROCESSOR(EnergyBudget,
                                   "energy budget",
                                   27,
                                   ({"energy.csv"}),
                                   [](const DynamicRun &) { return true; })
  } // namespace dynamics
} // namespace mbshell
