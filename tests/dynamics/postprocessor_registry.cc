// A postprocessor registered from outside the library, as a user adds an
// output: one class and one MBSHELL_REGISTER_POSTPROCESSOR line. Checked:
// the registry lists the standard postprocessors and this one in their
// order; DynamicParameters::outputs() names its file (so a new run in the
// directory removes it, doc/failure-modes.md); add_standard_postprocessors
// adds it to a run, which calls it at every state: its count equals the
// rows of timeseries.csv, and it writes its file at the end. The flow
// fields, wanted by coupled runs only, are not made for the reduced model.

#include <deal.II/base/mpi.h>

#include <mbshell/core/output_manifest.h>
#include <mbshell/dynamics/dynamic_parameters.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/postprocessor.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "../tests.h"

using namespace mbshell;

namespace
{
  /// Counts the states of a run and writes the count at its end.
  class StepCounter : public dynamics::Postprocessor
  {
  public:
    explicit StepCounter(const dynamics::DynamicRun &run)
      : file(run.parameters().output.directory + "/counts.csv")
    {
    }
    void
    step(const postprocess::BubbleState &) override
    {
      ++states;
    }
    void
    finish() override
    {
      std::ofstream out(output_manifest::recorded(file));
      out << "states\n" << states << '\n';
    }

  private:
    const std::string file;
    unsigned int      states = 0;
  };
} // namespace

MBSHELL_REGISTER_POSTPROCESSOR(StepCounter,
                               "step counter",
                               65,
                               ({"counts.csv"}),
                               [](const dynamics::DynamicRun &) {
                                 return true;
                               })

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                            out = golden_output(0., 0.);

  std::string names;
  for (const auto &e : dynamics::registered_postprocessors())
    names += (names.empty() ? "" : ", ") + e.name;
  out << "registered: " << names << std::endl;
  MBSHELL_CHECK(
    names ==
      "time series, period table, contact, energy budget, shell curves, extreme "
      "shapes, flow fields, flow fields HDF5, progress, step "
      "counter, "
      "resonance",
    "registry " << names);
  const auto files = dynamics::DynamicParameters::outputs();
  const bool named =
    std::find(files.begin(), files.end(), "counts.csv") != files.end() &&
    std::find(files.begin(), files.end(), "timeseries.csv") != files.end() &&
    std::find(files.begin(), files.end(), "checkpoint.bin*") != files.end();
  out << "outputs() names counts.csv: " << named << std::endl;
  MBSHELL_CHECK(named, "outputs() lacks a registered file");

  // The reduced model of the sphere, one period at 1 MHz.
  dynamics::DynamicParameters p;
  p.forcing.type      = Forcing::Type::acoustic;
  p.forcing.amplitude = 0.1;
  p.forcing.periods   = 1.;
  p.model             = dynamics::Model::reduced;
  p.output.directory  = "out";
  p.output.test_mode  = true;
  std::filesystem::remove_all("out");
  std::filesystem::create_directories("out");
  {
    dynamics::DynamicRun run(p, MPI_COMM_WORLD);
    run.add_standard_postprocessors();
    run.run();
  }
  unsigned int rows = 0, counted = 0;
  {
    std::ifstream series("out/timeseries.csv"), counts("out/counts.csv");
    std::string   line;
    while (std::getline(series, line))
      ++rows;
    std::getline(counts, line);
    counts >> counted;
  }
  out << "counted every state of timeseries.csv: "
      << (rows > 10 && counted == rows - 1) << std::endl;
  MBSHELL_CHECK(rows > 10 && counted == rows - 1,
                counted << " states counted, timeseries.csv has " << rows
                        << " lines");
  const bool no_flow = !std::filesystem::exists("out/flow.pvd");
  out << "no flow fields for the reduced model: " << no_flow << std::endl;
  MBSHELL_CHECK(no_flow, "flow fields written by a reduced run");

  // Output/Postprocessors without the counter (the default lists it).
  const bool listed_by_default =
    std::find(p.postprocessors.begin(),
              p.postprocessors.end(),
              "step counter") != p.postprocessors.end();
  p.postprocessors.erase(std::find(p.postprocessors.begin(),
                                   p.postprocessors.end(),
                                   "step counter"));
  std::filesystem::remove_all("out");
  std::filesystem::create_directories("out");
  {
    dynamics::DynamicRun run(p, MPI_COMM_WORLD);
    run.add_standard_postprocessors();
    run.run();
  }
  const bool left_out = !std::filesystem::exists("out/counts.csv") &&
                        std::filesystem::exists("out/timeseries.csv");
  out << "listed by default: " << listed_by_default
      << "; left out of Output/Postprocessors, not run: " << left_out
      << std::endl;
  MBSHELL_CHECK(listed_by_default && left_out,
                "Output/Postprocessors not obeyed");
}
