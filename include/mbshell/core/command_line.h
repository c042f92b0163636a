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
   *   program FILE.prm | program --validate FILE.prm | program
   * --print-parameters With --print-parameters the documented defaults are
   * printed; otherwise the file is parsed into prm (which throws on a bad
   * entry).
   */
  struct CommandLine
  {
    enum class Action
    {
      run,
      validate,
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
                     dealii::ParameterHandler &prm);
} // namespace mbshell

#endif
