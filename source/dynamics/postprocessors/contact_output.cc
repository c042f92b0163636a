// contact.csv: the shell's self-contact over a run with the contact barrier
// (doc/contact.md), one row per state (rank 0).

#include <mbshell/core/checkpoint.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessor.h>
#include <mbshell/shell/contact_barrier.h>

#include <cstdint>
#include <memory>

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// t, the smallest distance between non-neighbouring pieces of the
      /// shell and against the gap d_hat, the pairs within the gap and the
      /// contact energy.
      class ContactOutput : public Postprocessor
      {
      public:
        explicit ContactOutput(const DynamicRun &run)
          : run(run)
        {
          if (run.is_root())
            table = std::make_unique<CsvTable>(
              run.parameters().output.directory + "/contact.csv",
              "t,t_us,min_gap_um,min_gap_over_gap,active_pairs,"
              "contact_energy_J",
              run.parameters().output.resume);
        }
        void
        step(const postprocess::BubbleState &s) override
        {
          if (!table)
            return;
          const shell::ContactBarrier &contact = *run.scene().contact_geometry;
          const auto                   q       = run.shape();
          const Scales                &sc      = run.scales();
          const double                 gap     = contact.min_distance(q);
          table->row() << s.t << ',' << s.t * sc.time * 1e6 << ','
                       << gap * sc.length * 1e6 << ',' << gap / contact.gap()
                       << ',' << contact.active_pairs(q) << ','
                       << contact.energy(q) * sc.pressure * sc.length *
                            sc.length * sc.length
                       << '\n';
          table->end_row();
        }
        void
        save(checkpoint::Out &archive) const override
        {
          const std::uintmax_t rows = table->position();
          archive << rows;
        }
        void
        load(checkpoint::In &archive) override
        {
          std::uintmax_t rows;
          archive >> rows;
          if (table)
            table->truncate(rows);
        }

      private:
        const DynamicRun         &run;
        std::unique_ptr<CsvTable> table;
      };
    } // namespace

    MBSHELL_REGISTER_POSTPROCESSOR(
      ContactOutput,
      "contact",
      25,
      ({"contact.csv"}),
      [](const DynamicRun &run) {
        return run.parameters().contact.mode ==
               shell::ContactParameters::Mode::barrier;
      })
  } // namespace dynamics
} // namespace mbshell
