#include <mbshell/core/kill_point.h>

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace mbshell
{
  namespace
  {
    struct Target
    {
      std::string   name;
      unsigned long arrival = 1, arrivals = 0;

      Target()
      {
        const char *setting = std::getenv("MBSHELL_KILL_AT");
        if (setting == nullptr)
          return;
        name             = setting;
        const auto colon = name.find(':');
        if (colon != std::string::npos)
          {
            arrival = std::strtoul(name.c_str() + colon + 1, nullptr, 10);
            name.resize(colon);
          }
      }
    };
  } // namespace

  void
  kill_point(const char *name)
  {
    static Target target;
    if (!target.name.empty() && target.name == name &&
        ++target.arrivals == target.arrival)
      ::kill(::getpid(), SIGKILL);
  }
} // namespace mbshell
