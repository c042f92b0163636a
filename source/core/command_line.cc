#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/command_line.h>

#include <iostream>

namespace mbshell
{
  CommandLine
  parse_command_line(int                       argc,
                     char                    **argv,
                     const std::string        &program,
                     dealii::ParameterHandler &prm)
  {
    CommandLine c;
    if (argc == 2 && std::string(argv[1]) == "--print-parameters")
      {
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
        c.action = CommandLine::Action::done;
        return c;
      }
    const bool validate = (argc == 3 && std::string(argv[1]) == "--validate");
    if (!(argc == 2 || validate))
      {
        std::cerr << "usage: " << program
                  << " [--validate] FILE.prm | --print-parameters" << std::endl;
        return c;
      }
    c.file = argv[argc - 1];
    c.action =
      validate ? CommandLine::Action::validate : CommandLine::Action::run;
    prm.parse_input(c.file);
    return c;
  }
} // namespace mbshell
