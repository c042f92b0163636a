#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/checkpoint.h>
#include <mbshell/core/command_line.h>
#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/core/program.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace mbshell
{
  using namespace dealii;

  void
  OutputParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    add_parameter(prm,
                  "Directory",
                  directory,
                  "Everything is written here.",
                  Patterns::FileName(Patterns::FileName::output));
    add_parameter(prm,
                  "Test mode",
                  test_mode,
                  "Suppress wall times (deterministic output for tests).");
    prm.leave_subsection();
  }

  void
  OutputParameters::check() const
  {
    if (directory.empty())
      throw BadParameter("Output/Directory", "", "a non-empty path");
  }

  namespace
  {
    /**
     * A program started without a launcher is an MPI singleton. Open MPI
     * then spawns an orted daemon and initialises every transport, which
     * took 0.45 of the static study's 3 s (doc/benchmarks.md). One process
     * needs neither: run it isolated, with the self transport and the ob1
     * messaging layer (0.06 s). Settings the user made win; a launched job
     * (Open MPI's mpirun, PMIx, PMI) is left alone.
     */
    void
    configure_singleton_mpi()
    {
      for (const char *launcher :
           {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(launcher))
          return;
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
      setenv("OMPI_MCA_btl", "self", 0);
      setenv("OMPI_MCA_pml", "ob1", 0);
    }
  } // namespace

  namespace
  {
    /**
     * deal.II's exceptions (a parameter file's errors among them) print
     * the source line, the violated condition and a stack trace around
     * their message: the message alone, unless MBSHELL_DEBUG is set.
     */
    std::string
    brief(const std::string &what)
    {
      const std::string info = "Additional information:";
      const auto        a    = what.find(info);
      if (a == std::string::npos || std::getenv("MBSHELL_DEBUG"))
        return what;
      auto b = what.find("Stacktrace:", a);
      if (b == std::string::npos)
        b = what.find("-----", a);
      std::string        message, word;
      std::istringstream words(
        what.substr(a + info.size(), b - a - info.size()));
      while (words >> word)
        message += (message.empty() ? "" : " ") + word;
      return message + " (MBSHELL_DEBUG=1 for the details)";
    }
  } // namespace

  namespace
  {
    /// name matches pattern, whose '*' stand for any characters.
    bool
    matches(const char *pattern, const char *name)
    {
      if (*pattern == '\0')
        return *name == '\0';
      if (*pattern == '*')
        return matches(pattern + 1, name) ||
               (*name != '\0' && matches(pattern, name + 1));
      return *name == *pattern && matches(pattern + 1, name + 1);
    }

    /**
     * Takes an exclusive lock (flock) on DIRECTORY/.mbshell-lock for the
     * rest of the process, so that a second run cannot write into the
     * directory of a run under way; returns why not ("" once held). The
     * kernel releases the lock when the process ends, however it ends, so
     * the lock file a killed run leaves is no obstacle.
     */
    std::string
    lock_directory(const std::string &directory, const std::string &program)
    {
      const std::string file = directory + "/.mbshell-lock";
      const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd < 0)
        return "cannot open the lock file " + file + ": " +
               std::strerror(errno);
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
          std::ifstream in(file);
          std::string   holder;
          std::getline(in, holder);
          ::close(fd);
          return "the output directory " + directory +
                 " is in use by another run (" +
                 (holder.empty() ? std::string("holder unknown") : holder) +
                 "; lock file " + file +
                 "): wait for it to end, or choose another Output/Directory";
        }
      char host[256] = "unknown";
      ::gethostname(host, sizeof(host) - 1);
      const std::string holder = program + ", PID " +
                                 std::to_string(::getpid()) + " on host " +
                                 host + "\n";
      if (::ftruncate(fd, 0) != 0 ||
          ::write(fd, holder.data(), holder.size()) !=
            static_cast<ssize_t>(holder.size()))
        return "cannot write the lock file " + file + ": " +
               std::strerror(errno);
      return ""; // fd stays open: the lock is held until the process ends
    }

    /// Remove what an earlier run of the program left in directory;
    /// returns how many entries.
    unsigned int
    clear_outputs(const std::string              &directory,
                  const std::vector<std::string> &patterns)
    {
      unsigned int n = 0;
      for (const auto &entry : std::filesystem::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          for (const auto &pattern : patterns)
            if (matches(pattern.c_str(), name.c_str()))
              {
                std::filesystem::remove_all(entry.path());
                ++n;
                break;
              }
        }
      return n;
    }
  } // namespace

  int
  run_program(Program &program, const std::string &name, int argc, char **argv)
  {
    configure_singleton_mpi();
    Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    try
      {
        ParameterHandler prm;
        program.add_parameters(prm);
        const CommandLine cl =
          parse_command_line(argc, argv, name, prm, program.can_resume());
        if (cl.action == CommandLine::Action::done)
          return 0;
        if (cl.action == CommandLine::Action::usage)
          return 2;
        if (cl.action == CommandLine::Action::resume)
          program.request_resume();
        program.check_parameters();
        if (cl.action == CommandLine::Action::validate)
          {
            if (root)
              std::cout << cl.file << ": valid" << std::endl;
            return 0;
          }
        // Nothing is written before the whole file has been checked.
        const std::string &directory = program.output().directory;
        // Rank 0 prepares the directory; every rank learns whether it could.
        std::string error, busy;
        if (root)
          try
            {
              std::filesystem::create_directories(directory);
              busy = lock_directory(directory, name);
              if (!busy.empty())
                throw std::runtime_error(busy);
              if (!program.output().resume)
                {
                  const unsigned int n =
                    clear_outputs(directory, program.owned_outputs());
                  if (n > 0)
                    std::cout << name << ": removed " << n
                              << " outputs of an earlier run from " << directory
                              << std::endl;
                }
              const std::string file = directory + "/parameters.prm";
              std::ofstream     used(file);
              try
                {
                  prm.print_parameters(used, ParameterHandler::PRM);
                }
              catch (const ExceptionBase &)
                {
                  used.setstate(std::ios::badbit); // deal.II's ExcIO
                }
              check_written(used, file);
            }
          catch (const std::exception &e)
            {
              error = e.what();
            }
        busy  = Utilities::MPI::broadcast(MPI_COMM_WORLD, busy, 0);
        error = Utilities::MPI::broadcast(MPI_COMM_WORLD, error, 0);
        if (!busy.empty())
          throw std::runtime_error(busy);
        if (!error.empty())
          throw WriteFailure(error);
        MPI_Barrier(MPI_COMM_WORLD);
        return program.run();
      }
    catch (const checkpoint::Interrupted &e)
      {
        std::cerr << name << ": " << e.what() << std::endl;
        return 128 + e.signal;
      }
    catch (const WriteFailure &e)
      {
        std::cerr << name << ": write error: " << e.what()
                  << "\nThe output written before is kept." << std::endl;
        return 4;
      }
    catch (const SolverFailure &e)
      {
        std::cerr << name << ": solver failure: " << e.what()
                  << "\nThe output written so far is kept." << std::endl;
        return 3;
      }
    catch (const std::exception &e)
      {
        std::cerr << name << ": error: " << brief(e.what()) << std::endl;
        return 1;
      }
  }
} // namespace mbshell
