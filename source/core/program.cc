#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/checkpoint.h>
#include <mbshell/core/command_line.h>
#include <mbshell/core/exceptions.h>
#include <mbshell/core/kill_point.h>
#include <mbshell/core/output_manifest.h>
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
    /**
     * Takes an exclusive lock (flock) on DIRECTORY/.mbshell-lock for the
     * rest of the process, so that a second run cannot write into the
     * directory of a run under way; returns the holder's refusal ("" once
     * held), and throws WriteFailure if the lock file cannot be written.
     * The kernel releases the lock when the process ends, however it ends,
     * so the lock file a killed run leaves is no obstacle.
     */
    std::string
    lock_directory(const std::string &directory, const std::string &program)
    {
      const std::string file = directory + "/.mbshell-lock";
      const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd < 0)
        throw WriteFailure("cannot create the lock file " + file + ": " +
                           std::strerror(errno) +
                           " (the output directory must be writable)");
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
        throw WriteFailure("cannot write the lock file " + file + ": " +
                           std::strerror(errno));
      return ""; // fd stays open: the lock is held until the process ends
    }

    /// Why a new run may not start in directory ("" if it may): outputs
    /// there that no record names (of a build that kept none), which it
    /// would neither delete nor want to write beside.
    std::string
    unrecorded_refusal(const std::string              &directory,
                       const std::vector<std::string> &patterns)
    {
      const auto unknown =
        output_manifest::unrecorded_outputs(directory, patterns);
      if (unknown.empty())
        return "";
      return "the output directory " + directory + " holds " +
             std::to_string(unknown.size()) + " outputs (" + unknown.front() +
             (unknown.size() > 1 ? ", ..." : "") +
             ") with no record of the run that wrote them (" +
             output_manifest::file_name +
             "): remove them, or choose another Output/Directory";
    }
  } // namespace

  int
  run_program(Program &program, const std::string &name, int argc, char **argv)
  {
    configure_singleton_mpi();
    Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    const unsigned int rank = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    const bool         root = rank == 0;
    // Until the run starts every rank fails alike (the same file, the
    // checks, the directory's state broadcast from rank 0): rank 0 says
    // why. In a run the failures a program decides on all ranks at once
    // are said by rank 0 too; any other by each rank that has it.
    bool running = false;
    auto report  = [&](const std::string &message, const bool agreed) {
      const bool once = !running || (agreed && program.failures_agreed());
      if (once && !root)
        return;
      // One write (std::cerr is unbuffered): under mpirun the pieces of
      // two ranks' messages would otherwise interleave.
      const std::string prefix =
        once || Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1 ?
           std::string() :
           "[rank " + std::to_string(rank) + "] ";
      std::cerr << (name + ": " + prefix + message + "\n") << std::flush;
    };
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
        std::string refusal, failure;
        if (root)
          try
            {
              std::filesystem::create_directories(directory);
              refusal = lock_directory(directory, name);
              if (refusal.empty() && !program.output().resume)
                refusal =
                  unrecorded_refusal(directory, program.owned_outputs());
              // A resume continues the outputs it finds, recorded or not
              // (a run of a build that kept no record): they become its own.
              if (refusal.empty() && program.output().resume)
                output_manifest::adopt_unrecorded(directory,
                                                  program.owned_outputs());
              if (refusal.empty() && !program.output().resume)
                {
                  const unsigned int n =
                    output_manifest::remove_recorded(directory);
                  if (n > 0)
                    std::cout << name << ": removed " << n
                              << " outputs an earlier run recorded in "
                              << directory << "/" << output_manifest::file_name
                              << std::endl;
                }
              if (refusal.empty())
                {
                  const std::string file = directory + "/parameters.prm";
                  std::ofstream     used(output_manifest::recorded(file));
                  try
                    {
                      prm.print_parameters(used, ParameterHandler::PRM);
                    }
                  catch (const ExceptionBase &)
                    {
                      used.setstate(std::ios::badbit); // deal.II's ExcIO
                    }
                  check_written(used, file);
                  kill_point("parameters-written");
                }
            }
          catch (const std::exception &e)
            {
              failure = e.what();
            }
        refusal = Utilities::MPI::broadcast(MPI_COMM_WORLD, refusal, 0);
        failure = Utilities::MPI::broadcast(MPI_COMM_WORLD, failure, 0);
        if (!refusal.empty())
          throw std::runtime_error(refusal);
        if (!failure.empty())
          throw WriteFailure(failure);
        MPI_Barrier(MPI_COMM_WORLD);
        running = true;
        return program.run();
      }
    catch (const checkpoint::Interrupted &e)
      {
        report(e.what(), true);
        return 128 + e.signal;
      }
    catch (const WriteFailure &e)
      {
        report("write error: " + std::string(e.what()) +
                 "\nThe output written before is kept.",
               true);
        return 4;
      }
    catch (const SolverFailure &e)
      {
        report("solver failure: " + std::string(e.what()) +
                 "\nThe output written so far is kept.",
               true);
        return 3;
      }
    catch (const std::exception &e)
      {
        report("error: " + brief(e.what()), false);
        return 1;
      }
  }
} // namespace mbshell
