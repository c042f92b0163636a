#ifndef mbshell_core_program_h
#define mbshell_core_program_h

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  /// The Output subsection every program has: where it writes, and whether
  /// wall times are suppressed (deterministic output for tests).
  struct OutputParameters
  {
    std::string directory; // the program's default
    bool        test_mode = false;
    /// Continue from the checkpoint in directory (the command line's
    /// --resume, not a file entry).
    bool resume = false;

    /// Directory and Test mode in the Output subsection, bound.
    void
    add_parameters(dealii::ParameterHandler &prm);
    /// Cross-checks after reading (throws BadParameter).
    void
    check() const;
  };

  /**
   * An mbshell program: its parameters, their cross-checks and its run.
   * run_program() gives every program the same driver: MPI, the command
   * line (FILE.prm, --validate FILE.prm, --resume FILE.prm,
   * --print-parameters, --help), the output
   * directory and its parameters.prm (written only after the whole file
   * was checked), and the exit codes: 0 done, 1 bad input or error,
   * 2 usage, 3 solver failure (the output written so far is kept),
   * 128 + the signal for a run stopped by SIGINT/SIGTERM after writing its
   * checkpoint.
   */
  class Program
  {
  public:
    virtual ~Program() = default;
    /// Declare every parameter, bound to the program's parameter structs
    /// (ParameterHandler::add_parameter and add_selection), so that reading
    /// the file sets them.
    virtual void
    add_parameters(dealii::ParameterHandler &prm) = 0;
    /// Cross-check what was read (throws BadParameter).
    virtual void
    check_parameters() = 0;
    virtual const OutputParameters &
    output() const = 0;
    /// Whether the program continues runs from checkpoints (--resume).
    virtual bool
    can_resume() const
    {
      return false;
    }
    /// --resume: continue from the checkpoints in the output directory.
    virtual void
    request_resume() = 0;
    /// The names (with * wildcards) of what the program writes into its
    /// output directory. A new run removes what an earlier one recorded
    /// (output_manifest); outputs of these names in a directory without a
    /// record make it refuse to start, so that no result of an unknown run
    /// stays beside the new parameters.prm.
    virtual std::vector<std::string>
    owned_outputs() const = 0;
    /// Whether the run's stops (a signal, a write or solver failure) are
    /// decided on all ranks alike, so that rank 0 alone reports them
    /// (false for runs that differ from rank to rank, like a sweep's).
    virtual bool
    failures_agreed() const
    {
      return true;
    }
    /// The run itself; returns the exit code.
    virtual int
    run() = 0;
  };

  /**
   * A program whose parameters are one struct with add_parameters(prm),
   * check() and an OutputParameters member output: the program adds only
   * its run().
   */
  template <typename Parameters>
  class ProgramWith : public Program
  {
  public:
    void
    add_parameters(dealii::ParameterHandler &prm) override
    {
      parameters.add_parameters(prm);
    }
    void
    check_parameters() override
    {
      parameters.check();
    }
    const OutputParameters &
    output() const override
    {
      return parameters.output;
    }
    void
    request_resume() override
    {
      parameters.output.resume = true;
    }

  protected:
    Parameters parameters;
  };

  int
  run_program(Program &program, const std::string &name, int argc, char **argv);

  /// main() of a program: run_program<ItsProgram>("name", argc, argv).
  template <typename ProgramType>
  int
  run_program(const std::string &name, int argc, char **argv)
  {
    ProgramType program;
    return run_program(program, name, argc, argv);
  }
} // namespace mbshell

#endif
