#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/command_line.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mbshell
{
  namespace
  {
    /// A parameter file's text, and whether a UTF-8 byte order mark (which
    /// deal.II cannot parse) was taken off its start.
    struct ParameterText
    {
      std::string text;
      bool        had_byte_order_mark = false;
    };

    ParameterText
    read_parameter_file(const std::string &file)
    {
      if (!std::filesystem::is_regular_file(file))
        throw std::runtime_error(file + (std::filesystem::exists(file) ?
                                           " is not a regular file" :
                                           " does not exist"));
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw std::runtime_error(file +
                                 " cannot be read: " + std::strerror(errno));
      ParameterText p;
      p.text.assign(std::istreambuf_iterator<char>(in),
                    std::istreambuf_iterator<char>());
      p.had_byte_order_mark = p.text.compare(0, 3, "\xEF\xBB\xBF") == 0;
      if (p.had_byte_order_mark)
        p.text.erase(0, 3);
      return p;
    }

    /**
     * A parameter file must be a regular file that sets something (an
     * empty file would run the default study). An entry set twice is
     * reported: deal.II keeps the last value, which is the convention, so
     * it is a warning, not an error.
     */
    void
    check_parameter_file(const std::string &file,
                         const std::string &text,
                         const std::string &program)
    {
      std::istringstream                  in(text);
      std::vector<std::string>            path;
      std::map<std::string, unsigned int> first_line;
      unsigned int                        number = 0, n_set = 0;
      for (std::string line; std::getline(in, line);)
        {
          ++number;
          std::istringstream words(line.substr(0, line.find('#')));
          std::string        word;
          if (!(words >> word))
            continue;
          if (word == "subsection")
            {
              std::string name;
              std::getline(words >> std::ws, name);
              path.push_back(name.substr(0, name.find_last_not_of(" \t") + 1));
            }
          else if (word == "end" && !path.empty())
            path.pop_back();
          else if (word == "set")
            {
              ++n_set;
              std::string rest;
              std::getline(words >> std::ws, rest);
              std::string entry = rest.substr(0, rest.find('='));
              entry = entry.substr(0, entry.find_last_not_of(" \t") + 1);
              std::string key;
              for (const auto &p : path)
                key += p + "/";
              key += entry;
              const auto [it, inserted] = first_line.emplace(key, number);
              if (!inserted)
                std::cerr << program << ": warning: " << file << ", line "
                          << number << ": " << key << " was set before (line "
                          << it->second << "); the last value counts"
                          << std::endl;
            }
        }
      if (n_set == 0)
        throw std::runtime_error(
          file + " sets no parameter; an empty file would run the default "
                 "study (--print-parameters lists the entries)");
    }
  } // namespace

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
      " [--validate | --resume] FILE.prm | --print-parameters | --describe "
      "| --help\n"
      "  FILE.prm            run the study of the parameter file\n"
      "  --validate FILE.prm check the file (every cross-check) and stop\n"
      "  --resume FILE.prm   continue from the checkpoint in the file's "
      "Output/Directory\n"
      "  --print-parameters  every entry with its default and documentation, "
      "as a file to edit\n"
      "  --describe          every entry with its documentation and allowed "
      "values (ranges, choices)\n";
    if (argc == 2 && (first == "--help" || first == "-h"))
      {
        std::cout << usage;
        c.action = CommandLine::Action::done;
        return c;
      }
    if (argc == 2 && (first == "--print-parameters" || first == "--describe"))
      {
        prm.print_parameters(std::cout,
                             first == "--describe" ?
                               dealii::ParameterHandler::Description :
                               dealii::ParameterHandler::PRM);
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
    c.file                = argv[argc - 1];
    c.action              = !option               ? CommandLine::Action::run :
                            first == "--validate" ? CommandLine::Action::validate :
                                                    CommandLine::Action::resume;
    const ParameterText p = read_parameter_file(c.file);
    check_parameter_file(c.file, p.text, program);
    // From the file itself, so that deal.II's messages name it; a file
    // that starts with a byte order mark from its text.
    if (p.had_byte_order_mark)
      prm.parse_input_from_string(p.text, "", false);
    else
      prm.parse_input(c.file);
    return c;
  }
} // namespace mbshell
