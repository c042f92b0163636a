#include <mbshell/core/exceptions.h>
#include <mbshell/core/output_manifest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace mbshell
{
  namespace output_manifest
  {
    namespace
    {
      namespace fs = std::filesystem;

      /// One spelling per directory ("out/", "./out" and "out" are one).
      std::string
      normal(const fs::path &directory)
      {
        const std::string d = directory.lexically_normal().string();
        return d.size() > 1 && d.back() == '/' ? d.substr(0, d.size() - 1) : d;
      }

      /// The names a record lists; only plain names (and NAME/ for a
      /// folder) count, so that a damaged record cannot reach outside its
      /// directory.
      std::set<std::string>
      read_record(const std::string &directory)
      {
        std::set<std::string> names;
        std::ifstream         in(directory + "/" + file_name);
        std::string           name;
        while (std::getline(in, name))
          {
            const std::string plain = !name.empty() && name.back() == '/' ?
                                        name.substr(0, name.size() - 1) :
                                        name;
            if (!plain.empty() && plain != "." && plain != ".." &&
                plain.find('/') == std::string::npos)
              names.insert(name);
          }
        return names;
      }

      /// What this process knows to be recorded, per directory (read
      /// from the record on first use: a resumed run records no name
      /// twice).
      std::map<std::string, std::set<std::string>> &
      known()
      {
        static std::map<std::string, std::set<std::string>> names;
        return names;
      }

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
    } // namespace

    const std::string &
    recorded(const std::string &path)
    {
      const bool     folder = !path.empty() && path.back() == '/';
      const fs::path p =
        fs::path(folder ? path.substr(0, path.size() - 1) : path);
      const std::string directory =
        normal(p.has_parent_path() ? p.parent_path() : fs::path("."));
      const std::string name = p.filename().string() + (folder ? "/" : "");
      auto              here = known().find(directory);
      if (here == known().end())
        here = known().emplace(directory, read_record(directory)).first;
      if (here->second.count(name) > 0)
        return path;
      // One write() in append mode: the ranks of a parallel run may record
      // their pieces in one record at the same time.
      const std::string record = directory + "/" + file_name;
      const std::string line   = name + "\n";
      const int         fd =
        ::open(record.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
      const bool written = fd >= 0 && ::write(fd, line.data(), line.size()) ==
                                        static_cast<ssize_t>(line.size());
      const std::string why = std::strerror(errno);
      if (fd >= 0)
        ::close(fd);
      if (!written)
        throw WriteFailure("cannot record the output " + path + " in " +
                           record + ": " + why);
      here->second.insert(name);
      return path;
    }

    unsigned int
    remove_recorded(const std::string &directory_as_given)
    {
      const std::string directory = normal(directory_as_given);
      unsigned int      n         = 0;
      for (const std::string &name : read_record(directory))
        {
          const bool        folder = name.back() == '/';
          const std::string path =
            directory + "/" + (folder ? name.substr(0, name.size() - 1) : name);
          std::error_code error;
          if (folder)
            {
              if (!fs::is_directory(path, error))
                continue;
              n += remove_recorded(path);
              if (fs::is_empty(path, error) && fs::remove(path, error))
                ++n;
            }
          else if (fs::remove(path, error))
            ++n;
        }
      fs::remove(directory + "/" + file_name);
      known().erase(directory);
      return n;
    }

    std::vector<std::string>
    unrecorded_outputs(const std::string              &directory,
                       const std::vector<std::string> &patterns)
    {
      std::vector<std::string> found;
      if (fs::exists(directory + "/" + file_name))
        return found;
      for (const auto &entry : fs::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          for (const auto &pattern : patterns)
            if (matches(pattern.c_str(), name.c_str()))
              {
                found.push_back(name);
                break;
              }
        }
      return found;
    }

    void
    adopt_unrecorded(const std::string              &directory,
                     const std::vector<std::string> &patterns)
    {
      for (const std::string &name : unrecorded_outputs(directory, patterns))
        recorded(directory + "/" + name +
                 (fs::is_directory(directory + "/" + name) ? "/" : ""));
    }
  } // namespace output_manifest
} // namespace mbshell
