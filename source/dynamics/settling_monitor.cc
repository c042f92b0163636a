// Until settled: the run's per-period speeds against the settling rule
// (dynamics/settling_monitor.h, doc/sweeps.md).

#include <deal.II/base/numbers.h>

#include <mbshell/core/settling.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/postprocess/period_table.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/vector.hpp>

#include <iostream>

#include "settling_monitor.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// Closes the periods as periods.csv does and ends the run at the
      /// first period end at which the rule holds.
      class SettlingMonitor : public Postprocessor
      {
      public:
        explicit SettlingMonitor(const DynamicRun &run)
          : run(run)
          , statistics(2. * dealii::numbers::PI)
        {
        }
        void
        step(const postprocess::BubbleState &s) override
        {
          for (const auto &p : statistics.add(s))
            speeds.push_back(postprocess::mean_speed(p, run.scales()));
        }
        bool
        finished() const override
        {
          return settling_verdict(speeds, run.parameters().forcing.settling)
            .settled;
        }
        void
        finish() override
        {
          const auto v =
            settling_verdict(speeds, run.parameters().forcing.settling);
          if (run.is_root())
            std::cout << (v.settled ? "settled after " : "not settled in ")
                      << v.periods << " periods: u = " << v.u << " +- "
                      << v.uncertainty << " m/s" << std::endl;
        }
        void
        save(checkpoint::Out &archive) const override
        {
          archive << statistics << speeds;
        }
        void
        load(checkpoint::In &archive) override
        {
          archive >> statistics >> speeds;
        }

      private:
        const DynamicRun             &run;
        postprocess::PeriodStatistics statistics;
        std::vector<double>           speeds; // m/s, one per period
      };
    } // namespace

    std::unique_ptr<Postprocessor>
    make_settling_monitor(const DynamicRun &run)
    {
      return std::make_unique<SettlingMonitor>(run);
    }
  } // namespace dynamics
} // namespace mbshell
