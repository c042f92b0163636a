#include <deal.II/base/utilities.h>

#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessors.h>
#include <mbshell/postprocess/flow_output.h>
#include <mbshell/postprocess/shape_output.h>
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
      if (run.is_root())
        postprocess::write_pvd(in_output_directory(run, pvd_name), records);
    }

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
      std::ofstream out(in_output_directory(run, "resonance.csv"));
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
      std::ofstream sp(in_output_directory(run, "spectrum.csv"));
      sp.precision(10);
      sp << "f_MHz,amplitude\n";
      for (unsigned int k = 0; k < spectrum.frequency.size() &&
                               spectrum.frequency[k] <= 4. * spectrum.peak;
           ++k)
        sp << spectrum.frequency[k] << ',' << spectrum.amplitude[k] << '\n';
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
