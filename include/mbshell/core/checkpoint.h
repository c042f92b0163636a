#ifndef mbshell_core_checkpoint_h
#define mbshell_core_checkpoint_h

#include <cstdint>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace boost
{
  namespace archive
  {
    class binary_oarchive;
    class binary_iarchive;
  } // namespace archive
} // namespace boost

namespace mbshell
{
  /**
   * Checkpoints of a run (doc/checkpoints.md): boost binary archives,
   * written atomically (a temporary file renamed over the old checkpoint,
   * so a half-written one never replaces a good one), and the stop request
   * of SIGINT/SIGTERM, which a run answers by finishing its step, writing a
   * checkpoint and throwing Interrupted.
   */
  namespace checkpoint
  {
    using Out = boost::archive::binary_oarchive;
    using In  = boost::archive::binary_iarchive;

    /// Replace filename by what write puts into an archive (one process).
    void
    write_atomically(const std::string                &filename,
                     const std::function<void(Out &)> &write);
    /// Read the archive of filename (throws if it is missing or damaged).
    void
    read(const std::string &filename, const std::function<void(In &)> &read);

    /// While one exists, SIGINT and SIGTERM only record a stop request.
    class StopRequestHandler
    {
    public:
      StopRequestHandler();
      ~StopRequestHandler();
      /// The signal received (0: none).
      static int
      signal();

    private:
      void (*previous_int)(int);
      void (*previous_term)(int);
    };

    /// A run stopped on request after its checkpoint was written.
    class Interrupted : public std::runtime_error
    {
    public:
      Interrupted(const int signal, const std::string &what)
        : std::runtime_error(what)
        , signal(signal)
      {
      }
      const int signal;
    };
  } // namespace checkpoint

  /**
   * A CSV table that a resumed run continues: open() writes the header
   * (fresh) or appends (resumed); position() is the size of the rows
   * written (each row flushed), truncate() cuts the file back to such a
   * size, so that a resumed run drops the rows written after its
   * checkpoint. A failed write throws, naming the file.
   */
  class CsvTable
  {
  public:
    CsvTable(const std::string &filename,
             const std::string &header,
             const bool         append);
    std::ostream &
    row()
    {
      return out;
    }
    /// Flush the row just written; throws if the file refused it.
    void
    end_row();
    std::uintmax_t
    position();
    void
    truncate(const std::uintmax_t size);

  private:
    const std::string filename;
    std::ofstream     out;
  };
} // namespace mbshell

#endif
