#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/command_line.h>

#include <iostream>

namespace mbshell
{
  CommandLine
  parse_command_line(int                       argc,
                     char                    **argv,
                     const std::string        &program,
                     dealii::ParameterHandler &prm,
                     const bool                can_resume)
  {
    CommandLine       c;
    const std::string first = argc >= 2 ? argv[1] : "";
    const std::string usage =
      "usage: " + program +
      " [--validate | --resume] FILE.prm | --print-parameters | --help\n"
      "  FILE.prm            run the study of the parameter file\n"
      "  --validate FILE.prm check the file (every cross-check) and stop\n"
      "  --resume FILE.prm   continue from the checkpoint in the file's "
      "Output/Directory\n"
      "  --print-parameters  every entry with its default and allowed values\n";
    if (argc == 2 && (first == "--help" || first == "-h"))
      {
        std::cout << usage;
        c.action = CommandLine::Action::done;
        return c;
      }
    if (argc == 2 && first == "--print-parameters")
      {
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
        c.action = CommandLine::Action::done;
        return c;
      }
    const bool option =
      argc == 3 && (first == "--validate" || first == "--resume");
    if (!(argc == 2 && first.rfind("-", 0) != 0) && !option)
      {
        std::cerr << usage;
        return c;
      }
    if (first == "--resume" && !can_resume)
      {
        std::cerr << program
                  << ": --resume: this program writes no checkpoints "
                     "(mbshell-dynamics and mbshell-sweep do)"
                  << std::endl;
        return c;
      }
    c.file   = argv[argc - 1];
    c.action = !option               ? CommandLine::Action::run :
               first == "--validate" ? CommandLine::Action::validate :
                                       CommandLine::Action::resume;
    prm.parse_input(c.file);
    return c;
  }
} // namespace mbshell
