#ifndef mbshell_core_command_line_h
#define mbshell_core_command_line_h

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  /**
   * The command line every mbshell program accepts:
   *   program [--validate | --resume] FILE.prm | --print-parameters | --help
   * With --print-parameters the documented defaults are printed; --resume
   * is usage for a program that cannot resume; otherwise the file is
   * parsed into prm (which throws on a bad entry).
   */
  struct CommandLine
  {
    enum class Action
    {
      run,
      validate,
      resume,
      done,  // defaults printed
      usage, // wrong arguments, usage printed
    };
    Action      action = Action::usage;
    std::string file;
  };

  CommandLine
  parse_command_line(int                       argc,
                     char                    **argv,
                     const std::string        &program,
                     dealii::ParameterHandler &prm,
                     const bool                can_resume = false);
} // namespace mbshell

#endif
