// extremes.csv and extreme-shapes.csv (doc/dynamics-outputs.md).

#include <mbshell/core/exceptions.h>
#include <mbshell/shell/shape_modes.h>

#include <boost/serialization/vector.hpp>

#include <iostream>

#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /**
       * The shell at the maximum compression and the maximum expansion (least
       * and largest volume) of every forcing period, beside the static
       * equilibria at the overpressures +eps and -eps of the forcing's
       * amplitude (rank 0, doc/dynamics-outputs.md): extremes.csv, one row
       * per shape (time, far-field overpressure then, V/V0, the volume
       * centroid z_cm and the pole midpoint z_mid, the modes a2..a6), and
       * extreme-shapes.csv, their x-z curves (lab frame).
       */
      class ExtremeShapesOutput : public Postprocessor
      {
      public:
        explicit ExtremeShapesOutput(const DynamicRun &run);
        void
        step(const postprocess::BubbleState &s) override;
        void
        save(checkpoint::Out &archive) const override;
        void
        load(checkpoint::In &archive) override;

        /// A shape of the period, and its time.
        struct Extreme
        {
          double                 t = 0., V_over_V0 = 0.;
          dealii::Vector<double> q;

          template <class Archive>
          void
          serialize(Archive &ar, const unsigned int)
          {
            ar &t &V_over_V0 &q;
          }
        };

      private:
        void
        write(const unsigned int period,
              const std::string &kind,
              const std::string &source,
              const Extreme     &e,
              const double       eps_far);

        const DynamicRun         &run;
        unsigned int              period = 0; // the open one, from 0
        Extreme                   compression, expansion;
        std::unique_ptr<CsvTable> table, curves;
      };
    } // namespace

    ExtremeShapesOutput::ExtremeShapesOutput(const DynamicRun &run)
      : run(run)
    {
      if (!run.is_root())
        return;
      const bool resume = run.parameters().output.resume;
      table             = std::make_unique<CsvTable>(
        in_output_directory(run, "extremes.csv"),
        "period,kind,source,t_us,eps_far,V_over_V0,z_cm_um,z_mid_um,a2,a3,a4,"
                    "a5,a6",
        resume);
      curves =
        std::make_unique<CsvTable>(in_output_directory(run,
                                                       "extreme-shapes.csv"),
                                   "period,kind,source,xi,x_um,z_um",
                                   resume);
      if (resume)
        return;
      // The static shapes once, as period 0. Past the static snap the
      // branch from the stress-free shape has no equilibrium: the run goes
      // on without that static shape.
      const double eps = run.parameters().forcing.amplitude;
      for (const double sign : {1., -1.})
        try
          {
            Extreme e;
            e.q         = run.static_equilibrium(sign * eps);
            e.V_over_V0 = run.scene().model.volume(e.q) /
                          run.scene().model.reference_volume();
            write(0,
                  sign > 0 ? "compression" : "expansion",
                  "static",
                  e,
                  sign * eps);
          }
        catch (const SolverFailure &failure)
          {
            std::cerr << "extremes.csv: no static shape at eps = " << sign * eps
                      << ": " << failure.what() << std::endl;
          }
    }

    void
    ExtremeShapesOutput::step(const postprocess::BubbleState &s)
    {
      const double T = 2. * numbers::PI;
      // A period closes with the first state at or after its end.
      if (s.t >= (period + 1) * T - 1e-9 * T && !(compression.q.size() == 0))
        {
          if (table)
            {
              const auto &forcing = run.parameters().forcing;
              for (const auto &[kind, e] :
                   {std::make_pair("compression", &compression),
                    std::make_pair("expansion", &expansion)})
                write(period + 1,
                      kind,
                      "dynamic",
                      *e,
                      forcing.far_field_pressure(e->t, 1.) - 1.);
            }
          compression = Extreme();
          expansion   = Extreme();
          ++period;
        }
      if ((compression.q.size() == 0) || s.V_over_V0 < compression.V_over_V0)
        compression = {s.t, s.V_over_V0, run.shape()};
      if ((expansion.q.size() == 0) || s.V_over_V0 > expansion.V_over_V0)
        expansion = {s.t, s.V_over_V0, run.shape()};
    }

    void
    ExtremeShapesOutput::write(const unsigned int period,
                               const std::string &kind,
                               const std::string &source,
                               const Extreme     &e,
                               const double       eps_far)
    {
      const auto  &model = run.scene().model;
      const auto  &curve = model.curve();
      const double um    = run.scales().length * 1e6;
      const double z_mid =
        0.5 * (curve.evaluate(e.q, 0.).z + curve.evaluate(e.q, 1.).z);
      const auto    a   = shell::shape_modes(model, e.q, 6);
      std::ostream &row = table->row();
      row << period << ',' << kind << ',' << source << ','
          << e.t * run.scales().time * 1e6 << ',' << eps_far << ','
          << e.V_over_V0 << ',' << model.centroid_z(e.q) * um << ','
          << z_mid * um;
      for (unsigned int n = 2; n <= 6; ++n)
        row << ',' << a[n];
      row << '\n';
      table->end_row();
      const unsigned int n = 8 * curve.n_elements();
      for (unsigned int i = 0; i <= n; ++i)
        {
          const double xi = double(i) / n;
          const auto   p  = curve.evaluate(e.q, xi);
          curves->row() << period << ',' << kind << ',' << source << ',' << xi
                        << ',' << p.x * um << ',' << p.z * um << '\n';
        }
      curves->end_row();
    }

    void
    ExtremeShapesOutput::save(checkpoint::Out &archive) const
    {
      const std::uintmax_t rows   = table->position(),
                           points = curves->position();
      archive << period << compression << expansion << rows << points;
    }

    void
    ExtremeShapesOutput::load(checkpoint::In &archive)
    {
      std::uintmax_t rows, points;
      archive >> period >> compression >> expansion >> rows >> points;
      if (table)
        {
          table->truncate(rows);
          curves->truncate(points);
        }
    }

    MBSHELL_REGISTER_POSTPROCESSOR(ExtremeShapesOutput,
                                   "extreme shapes",
                                   40,
                                   ({"extremes.csv", "extreme-shapes.*"}),
                                   [](const DynamicRun &run) {
                                     return run.parameters().forcing.type ==
                                            Forcing::Type::acoustic;
                                   })
  } // namespace dynamics
} // namespace mbshell
