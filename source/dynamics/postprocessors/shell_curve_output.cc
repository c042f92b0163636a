// shell-NNNNN.vtu/.csv and shell.pvd (doc/dynamics-outputs.md).

#include <mbshell/shell/shape_output.h>

#include "collection_output.h"
#include "postprocessor_files.h"

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      /// shell-NNNNN.vtu/.csv and shell.pvd at the output interval (rank 0).
      class ShellCurveOutput : public CollectionOutput
      {
      public:
        explicit ShellCurveOutput(const DynamicRun &run);

      private:
        std::string
        write(const unsigned int index) override;
      };
    } // namespace

    ShellCurveOutput::ShellCurveOutput(const DynamicRun &run)
      : CollectionOutput(run, "shell.pvd")
    {
    }

    std::string
    ShellCurveOutput::write(const unsigned int index)
    {
      const std::string base = "shell-" + Utilities::int_to_string(index, 5);
      if (run.is_root())
        shell::write_shape(run.scene().model,
                           run.shape(),
                           run.scales().length * 1e6,
                           in_output_directory(run, base));
      return base + ".vtu";
    }

    MBSHELL_REGISTER_POSTPROCESSOR(
      ShellCurveOutput,
      "shell curves",
      30,
      ({"shell-*.csv", "shell-*.vtu", "shell.pvd"}),
      [](const DynamicRun &) { return true; })
  } // namespace dynamics
} // namespace mbshell
