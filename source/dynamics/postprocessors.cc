#include <deal.II/base/utilities.h>

#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessors.h>
#include <mbshell/postprocess/flow_output.h>
#include <mbshell/postprocess/shape_output.h>
#include <mbshell/time/coupled_bubble.h>

#include <iostream>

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
          in_output_directory(run, "timeseries.csv"), run.scales());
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
          in_output_directory(run, "periods.csv"), run.scales());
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
      : root(run.is_root())
    {
      if (root)
        progress =
          std::make_unique<ProgressReport>(std::cout,
                                           run.parameters().forcing.end_time(),
                                           run.scales().time * 1e6,
                                           run.parameters().output.test_mode);
    }

    void
    ProgressOutput::output(const postprocess::BubbleState &s,
                           const unsigned int)
    {
      if (progress)
        progress->line(s.t);
    }
  } // namespace dynamics
} // namespace mbshell
