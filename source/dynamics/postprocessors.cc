#include <deal.II/base/utilities.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/kill_point.h>
#include <mbshell/core/output_manifest.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessors.h>
#include <mbshell/postprocess/flow_output.h>
#include <mbshell/postprocess/shape_output.h>
#include <mbshell/shell/shape_modes.h>
#include <mbshell/time/coupled_bubble.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    namespace
    {
      std::string
      in_output_directory(const DynamicRun &run, const std::string &name)
      {
        return run.parameters().output.directory + "/" + name;
      }
    } // namespace

    MBSHELL_REGISTER_POSTPROCESSOR(TimeSeriesOutput,
                                   "time series",
                                   10,
                                   ({"timeseries.csv"}),
                                   [](const DynamicRun &) { return true; })

    TimeSeriesOutput::TimeSeriesOutput(const DynamicRun &run)
    {
      if (run.is_root())
        writer = std::make_unique<postprocess::TimeSeriesWriter>(
          in_output_directory(run, "timeseries.csv"),
          run.scales(),
          run.parameters().output.resume);
    }

    void
    TimeSeriesOutput::save(checkpoint::Out &archive) const
    {
      const std::uintmax_t rows = writer->table().position();
      archive << rows;
    }

    void
    TimeSeriesOutput::load(checkpoint::In &archive)
    {
      std::uintmax_t rows;
      archive >> rows;
      if (writer)
        writer->table().truncate(rows);
    }

    void
    TimeSeriesOutput::step(const postprocess::BubbleState &s)
    {
      if (writer)
        writer->write(s);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(PeriodTableOutput,
                                   "period table",
                                   20,
                                   ({"periods.csv"}),
                                   [](const DynamicRun &) { return true; })

    PeriodTableOutput::PeriodTableOutput(const DynamicRun &run)
      : statistics(2. * numbers::PI)
    {
      if (run.is_root())
        writer = std::make_unique<postprocess::PeriodTableWriter>(
          in_output_directory(run, "periods.csv"),
          run.scales(),
          run.parameters().output.resume);
    }

    void
    PeriodTableOutput::save(checkpoint::Out &archive) const
    {
      const std::uintmax_t rows = writer->table().position();
      archive << statistics << rows;
    }

    void
    PeriodTableOutput::load(checkpoint::In &archive)
    {
      std::uintmax_t rows;
      archive >> statistics >> rows;
      if (writer)
        writer->table().truncate(rows);
    }

    void
    PeriodTableOutput::step(const postprocess::BubbleState &s)
    {
      for (const auto &period : statistics.add(s))
        if (writer)
          writer->write(period);
    }

    CollectionOutput::CollectionOutput(const DynamicRun  &run,
                                       const std::string &pvd_name)
      : run(run)
      , pvd_name(pvd_name)
    {
    }

    void
    CollectionOutput::save(checkpoint::Out &archive) const
    {
      archive << records;
    }

    void
    CollectionOutput::load(checkpoint::In &archive)
    {
      archive >> records;
    }

    void
    CollectionOutput::output(const postprocess::BubbleState &s,
                             const unsigned int              index)
    {
      records.emplace_back(s.t * run.scales().time * 1e6, write(index));
      kill_point("collection-written"); // before its PVD record
      if (run.is_root())
        postprocess::write_pvd(in_output_directory(run, pvd_name), records);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(
      ShellCurveOutput,
      "shell curves",
      30,
      ({"shell-*.csv", "shell-*.vtu", "shell.pvd"}),
      [](const DynamicRun &) { return true; })

    ShellCurveOutput::ShellCurveOutput(const DynamicRun &run)
      : CollectionOutput(run, "shell.pvd")
    {
    }

    std::string
    ShellCurveOutput::write(const unsigned int index)
    {
      const std::string base = "shell-" + Utilities::int_to_string(index, 5);
      if (run.is_root())
        postprocess::write_shape(run.scene().model,
                                 run.shape(),
                                 run.scales().length * 1e6,
                                 in_output_directory(run, base));
      return base + ".vtu";
    }

    MBSHELL_REGISTER_POSTPROCESSOR(FlowFieldOutput,
                                   "flow fields",
                                   50,
                                   ({"flow_*.vtu", "flow_*.pvtu", "flow.pvd"}),
                                   [](const DynamicRun &run) {
                                     return run.is_coupled() &&
                                            run.parameters().flow_fields &&
                                            run.parameters().flow_format ==
                                              FlowFormat::vtu;
                                   })

    FlowFieldOutput::FlowFieldOutput(const DynamicRun &run)
      : CollectionOutput(run, "flow.pvd")
    {
    }

    std::string
    FlowFieldOutput::write(const unsigned int index)
    {
      const auto &solver = run.coupled_bubble().integrator();
      return postprocess::write_flow_fields(solver.navier_stokes(),
                                            solver.mesh_motion(),
                                            solver.solution(),
                                            run.parameters().output.directory,
                                            index);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(FlowFieldHdf5Output,
                                   "flow fields HDF5",
                                   55,
                                   ({"flow_*.h5", "flow.xdmf"}),
                                   [](const DynamicRun &run) {
                                     return run.is_coupled() &&
                                            run.parameters().flow_fields &&
                                            run.parameters().flow_format ==
                                              FlowFormat::hdf5;
                                   })

    FlowFieldHdf5Output::FlowFieldHdf5Output(const DynamicRun &run)
      : run(run)
    {
    }

    void
    FlowFieldHdf5Output::output(const postprocess::BubbleState &s,
                                const unsigned int              index)
    {
      const auto &solver = run.coupled_bubble().integrator();
      postprocess::write_flow_fields_hdf5(solver.navier_stokes(),
                                          solver.mesh_motion(),
                                          solver.solution(),
                                          run.parameters().output.directory,
                                          index,
                                          s.t * run.scales().time * 1e6,
                                          entries);
    }

    void
    FlowFieldHdf5Output::save(checkpoint::Out &archive) const
    {
      archive << entries;
    }

    void
    FlowFieldHdf5Output::load(checkpoint::In &archive)
    {
      archive >> entries;
    }

    MBSHELL_REGISTER_POSTPROCESSOR(ProgressOutput,
                                   "progress",
                                   60,
                                   ({}),
                                   [](const DynamicRun &) { return true; })

    ProgressOutput::ProgressOutput(const DynamicRun &run)
      : run(run)
    {
      if (run.is_root())
        progress =
          std::make_unique<ProgressReport>(std::cout,
                                           run.parameters().forcing.end_time(),
                                           run.scales().time * 1e6,
                                           run.parameters().output.test_mode);
    }

    void
    ProgressOutput::load(checkpoint::In &)
    {
      if (progress)
        progress->restart_at(run.time());
    }

    void
    ProgressOutput::output(const postprocess::BubbleState &s,
                           const unsigned int)
    {
      if (progress)
        progress->line(s.t);
    }

    MBSHELL_REGISTER_POSTPROCESSOR(ExtremeShapesOutput,
                                   "extreme shapes",
                                   40,
                                   ({"extremes.csv", "extreme-shapes.*"}),
                                   [](const DynamicRun &run) {
                                     return run.parameters().forcing.type ==
                                            Forcing::Type::acoustic;
                                   })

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

    MBSHELL_REGISTER_POSTPROCESSOR(ResonanceOutput,
                                   "resonance",
                                   70,
                                   ({"resonance.csv", "spectrum.csv"}),
                                   [](const DynamicRun &run) {
                                     return run.parameters().resonance.analyse;
                                   })

    ResonanceOutput::ResonanceOutput(const DynamicRun &run)
      : run(run)
    {
    }

    void
    ResonanceOutput::step(const postprocess::BubbleState &s)
    {
      const double t_us = s.t * run.scales().time * 1e6;
      if (s.dt > 0.)
        steps_us.push_back(s.dt * run.scales().time * 1e6);
      if (t_us >= run.parameters().resonance.skip_us)
        {
          record.t.push_back(t_us);
          record.y.push_back(s.R_eq);
        }
    }

    void
    ResonanceOutput::save(checkpoint::Out &archive) const
    {
      archive << record.t << record.y << steps_us;
    }

    void
    ResonanceOutput::load(checkpoint::In &archive)
    {
      archive >> record.t >> record.y >> steps_us;
    }

    void
    ResonanceOutput::finish()
    {
      if (!run.is_root())
        return;
      const auto &prm = run.parameters();
      AssertThrow(record.t.size() > 20 && !steps_us.empty(),
                  ExcMessage("resonance analysis: the record holds only " +
                             std::to_string(record.t.size()) + " samples"));
      // The FFT's uniform step: the median accepted step (the steps are
      // fixed after a start-up ramp, or adaptive).
      std::vector<double> sorted(steps_us);
      std::nth_element(sorted.begin(),
                       sorted.begin() + sorted.size() / 2,
                       sorted.end());
      const double dt_us = sorted[sorted.size() / 2];
      // Above the record's resolution: the step's own mean shift is not a
      // peak.
      const double record_us = record.t.back() - record.t.front();
      const auto   spectrum  = postprocess::amplitude_spectrum(
        record, dt_us, prm.resonance.padding, 1.5 / record_us);
      const auto fit =
        postprocess::fit_damped_oscillation(record, spectrum.peak);
      std::ofstream out(
        output_manifest::recorded(in_output_directory(run, "resonance.csv")));
      out.precision(10);
      out << "case,start_eps,step_eps,f_fft_MHz,f_fit_MHz,damping_per_us,"
             "record_us,bin_MHz,f_fit_std_MHz,damping_std_per_us,"
             "resolution_MHz,amplitude_R_over_R0,phase,offset_R_over_R0,t0_us,"
             "rms_residual_R_over_R0,"
             "fit_converged\n"
          << prm.resonance.label << ',' << prm.forcing.initial_overpressure()
          << ',' << prm.forcing.amplitude << ',' << spectrum.peak << ','
          << fit.frequency << ',' << fit.damping << ',' << record_us << ','
          << spectrum.bin << ',' << fit.frequency_std << ',' << fit.damping_std
          << ',' << spectrum.resolution << ',' << fit.amplitude << ','
          << fit.phase << ',' << fit.offset << ',' << record.t.front() << ','
          << fit.rms_residual << ',' << fit.converged << '\n';
      check_written(out, in_output_directory(run, "resonance.csv"));
      std::ofstream sp(
        output_manifest::recorded(in_output_directory(run, "spectrum.csv")));
      sp.precision(10);
      sp << "f_MHz,amplitude\n";
      for (unsigned int k = 0; k < spectrum.frequency.size() &&
                               spectrum.frequency[k] <= 4. * spectrum.peak;
           ++k)
        sp << spectrum.frequency[k] << ',' << spectrum.amplitude[k] << '\n';
      check_written(sp, in_output_directory(run, "spectrum.csv"));
      std::ostringstream line;
      line.precision(6);
      line << "resonance: f_fft = " << spectrum.peak
           << " MHz, f_fit = " << fit.frequency << " +- " << fit.frequency_std
           << " MHz, damping = " << fit.damping << " per us (record "
           << record_us << " us)";
      std::cout << line.str() << std::endl;
    }
  } // namespace dynamics
} // namespace mbshell
