#include <mbshell/core/checkpoint.h>
#include <mbshell/core/exceptions.h>
#include <mbshell/core/kill_point.h>
#include <mbshell/core/output_manifest.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/crc.hpp>

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iterator>
#include <sstream>

namespace mbshell
{
  namespace checkpoint
  {
    namespace
    {
      /// What a checkpoint file starts with: this tag, the CRC-32 of the
      /// payload (4 bytes, little-endian), the payload (a Boost archive).
      const std::string checksum_tag = "mbshell checkpoint, CRC-32:\n";

      std::string
      crc32_bytes(const std::string &bytes)
      {
        boost::crc_32_type crc;
        crc.process_bytes(bytes.data(), bytes.size());
        const std::uint32_t c = crc.checksum();
        std::string         out(4, '\0');
        for (unsigned int k = 0; k < 4; ++k)
          out[k] = static_cast<char>((c >> (8 * k)) & 0xff);
        return out;
      }
    } // namespace

    void
    write_atomically(const std::string                &filename,
                     const std::function<void(Out &)> &write)
    {
      // The archive goes to memory first: boost's archive reacts to a
      // failing file stream with exceptions from its destructor.
      std::ostringstream buffer;
      {
        Out archive(buffer);
        write(archive);
      }
      const std::string temporary = filename + ".tmp";
      output_manifest::recorded(filename);
      output_manifest::recorded(temporary);
      {
        std::ofstream     file(temporary, std::ios::binary | std::ios::trunc);
        const std::string bytes = buffer.str();
        const std::string crc   = crc32_bytes(bytes);
        file.write(checksum_tag.data(), checksum_tag.size());
        file.write(crc.data(), crc.size());
        file.write(bytes.data(), bytes.size());
        file.flush();
        if (!file)
          {
            file.close();
            std::filesystem::remove(temporary);
            throw WriteFailure("writing the checkpoint " + temporary +
                               " failed (disk full?); the previous "
                               "checkpoint is kept");
          }
      }
      kill_point("checkpoint-temporary");
      // rename() replaces the old file in one step (POSIX).
      std::error_code error;
      std::filesystem::rename(temporary, filename, error);
      if (error)
        throw WriteFailure("cannot replace the checkpoint " + filename + ": " +
                           error.message());
      kill_point("checkpoint-renamed"); // before the tables go on
    }

    void
    read(const std::string &filename, const std::function<void(In &)> &read)
    {
      std::ifstream file(filename, std::ios::binary);
      if (!file)
        throw std::runtime_error("no checkpoint " + filename +
                                 " to resume from");
      const std::string content((std::istreambuf_iterator<char>(file)),
                                std::istreambuf_iterator<char>());
      // The payload, checked against its CRC-32; a checkpoint without the
      // tag was written before checksums and is read as it is.
      std::string payload = content;
      if (content.compare(0, checksum_tag.size(), checksum_tag) == 0)
        {
          const std::size_t head = checksum_tag.size() + 4;
          if (content.size() < head)
            throw std::runtime_error("the checkpoint " + filename +
                                     " is damaged: it ends in its header");
          payload = content.substr(head);
          if (crc32_bytes(payload) != content.substr(checksum_tag.size(), 4))
            throw std::runtime_error(
              "the checkpoint " + filename +
              " is damaged: its CRC-32 checksum does not match its content");
        }
      std::istringstream stream(payload);
      try
        {
          In archive(stream);
          read(archive);
        }
      catch (const boost::archive::archive_exception &e)
        {
          throw std::runtime_error("the checkpoint " + filename +
                                   " is damaged: " + e.what());
        }
    }

    namespace
    {
      volatile std::sig_atomic_t received = 0;

      extern "C" void
      record_stop_request(int signal)
      {
        received = signal;
      }
    } // namespace

    // A request is not cleared: a process answers it once, by stopping
    // (a handler nested in another, a run's in a sweep's, keeps it).
    StopRequestHandler::StopRequestHandler()
    {
      previous_int  = std::signal(SIGINT, record_stop_request);
      previous_term = std::signal(SIGTERM, record_stop_request);
    }

    StopRequestHandler::~StopRequestHandler()
    {
      std::signal(SIGINT, previous_int);
      std::signal(SIGTERM, previous_term);
    }

    int
    StopRequestHandler::signal()
    {
      return received;
    }
  } // namespace checkpoint

  namespace
  {
    /// A table a resumed run would continue has lost rows (why: what).
    std::runtime_error
    lost_rows(const std::string &filename, const std::string &what)
    {
      return std::runtime_error(
        "cannot resume: " + filename + what +
        "; the run's outputs no longer match its checkpoint (start it afresh "
        "without --resume)");
    }
  } // namespace

  CsvTable::CsvTable(const std::string &filename,
                     const std::string &header,
                     const bool         append)
    : filename(filename)
  {
    // Not created again: its rows before the checkpoint would be lost.
    if (append && !std::filesystem::exists(filename))
      throw lost_rows(filename, " is missing, and the checkpoint continues it");
    out.open(output_manifest::recorded(filename),
             append ? std::ios::app : std::ios::trunc);
    if (!append)
      out << header << '\n';
    end_row();
    out << std::setprecision(12);
  }

  void
  CsvTable::end_row()
  {
    check_written(out, filename);
    kill_point("row-written");
  }

  std::uintmax_t
  CsvTable::position()
  {
    end_row();
    return std::filesystem::file_size(filename);
  }

  void
  CsvTable::truncate(const std::uintmax_t size)
  {
    out.close();
    // A table that is missing or shorter than the checkpoint records lost
    // rows the resumed run would not write again (resize_file would pad it
    // with NUL bytes): refused.
    std::error_code      error;
    const std::uintmax_t length = std::filesystem::file_size(filename, error);
    if (error || length < size)
      throw lost_rows(filename,
                      (error ? " is missing (" + error.message() + ")" :
                               " holds " + std::to_string(length) + " bytes") +
                        ", and the checkpoint needs its first " +
                        std::to_string(size) + " bytes");
    std::filesystem::resize_file(filename, size, error);
    if (error)
      throw std::runtime_error("cannot cut " + filename +
                               " back to its checkpoint: " + error.message());
    out.open(filename, std::ios::app);
    end_row();
  }
} // namespace mbshell
