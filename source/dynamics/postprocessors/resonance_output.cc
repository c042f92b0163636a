// resonance.csv and spectrum.csv (doc/dynamics-outputs.md).

#include <mbshell/core/output_manifest.h>
#include <mbshell/postprocess/resonance.h>

#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /**
       * The step response's breathing resonance (rank 0): the equivalent
       * radius R_eq(t) from Resonance/Skip on, its amplitude spectrum and a
       * least-squares damped-oscillation fit (postprocess/resonance.h), in
       * resonance.csv (one row) and spectrum.csv at the end of the run.
       */
      class ResonanceOutput : public Postprocessor
      {
      public:
        explicit ResonanceOutput(const DynamicRun &run);
        void
        step(const postprocess::BubbleState &s) override;
        void
        finish() override;
        void
        save(checkpoint::Out &archive) const override;
        void
        load(checkpoint::In &archive) override;

      private:
        const DynamicRun   &run;
        postprocess::Record record;   // t in us, R_eq / R0
        std::vector<double> steps_us; // accepted step sizes
      };
    } // namespace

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

    MBSHELL_REGISTER_POSTPROCESSOR(ResonanceOutput,
                                   "resonance",
                                   70,
                                   ({"resonance.csv", "spectrum.csv"}),
                                   [](const DynamicRun &run) {
                                     return run.parameters().resonance.analyse;
                                   })
  } // namespace dynamics
} // namespace mbshell
