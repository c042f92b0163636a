#ifndef mbshell_core_exceptions_h
#define mbshell_core_exceptions_h

#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mbshell
{
  /// A number for a message: ten significant digits, no trailing zeros
  /// (std::to_string prints 1e-7 as 0.000000).
  inline std::string
  format(const double x)
  {
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
  }

  /// A parameter has a value outside what the program accepts.
  class BadParameter : public std::runtime_error
  {
  public:
    BadParameter(const std::string &name,
                 const std::string &value,
                 const std::string &allowed)
      : std::runtime_error("parameter '" + name + "' = '" + value +
                           "' is not allowed: " + allowed)
    {
    }
  };

  /// A subsection's Initial step must lie between its Minimum step and its
  /// Maximum step (continuation and time stepping alike).
  inline void
  check_initial_step(const std::string &subsection,
                     const double       minimum,
                     const double       initial,
                     const double       maximum)
  {
    if (!(minimum <= maximum))
      throw BadParameter(subsection + "/Minimum step",
                         format(minimum),
                         "at most Maximum step (" + format(maximum) + ")");
    if (!(minimum <= initial && initial <= maximum))
      throw BadParameter(subsection + "/Initial step",
                         format(initial),
                         "a value between Minimum step (" + format(minimum) +
                           ") and Maximum step (" + format(maximum) + ")");
  }

  /// A solver could not continue (Newton divergence, step too small, ...).
  class SolverFailure : public std::runtime_error
  {
  public:
    explicit SolverFailure(const std::string &diagnosis)
      : std::runtime_error(diagnosis)
    {
    }
  };

  /// The shell touched itself in a run without a contact law
  /// (Contact/Self-contact = stop): the run ends as a solver failure does,
  /// and a sweep calls its status "contact".
  class SelfContactStop : public SolverFailure
  {
  public:
    using SolverFailure::SolverFailure;
  };

  /// A result file could not be written (exit status 4): a full disk, a
  /// file-size limit, a name taken by a directory.
  class WriteFailure : public std::runtime_error
  {
  public:
    explicit WriteFailure(const std::string &what)
      : std::runtime_error(what)
    {
    }
  };

  /// Flush a file just written; a failed write (a full disk, a name taken
  /// by a directory) is an error naming the file.
  inline void
  check_written(std::ostream &out, const std::string &filename)
  {
    out.flush();
    if (!out)
      throw WriteFailure("cannot write " + filename +
                         " (is the disk full, or the name taken by a "
                         "directory?)");
  }
} // namespace mbshell

#endif
