#include <mbshell/dynamics/postprocessor.h>

#include <algorithm>
#include <stdexcept>

namespace mbshell
{
  namespace dynamics
  {
    namespace
    {
      // A function's static, so that registrations from any translation
      // unit find it constructed.
      std::vector<PostprocessorEntry> &
      registry()
      {
        static std::vector<PostprocessorEntry> entries;
        return entries;
      }
    } // namespace

    PostprocessorRegistration::PostprocessorRegistration(
      PostprocessorEntry entry)
    {
      for (const auto &e : registry())
        if (e.name == entry.name || e.order == entry.order)
          throw std::logic_error("postprocessor '" + entry.name +
                                 "' registered twice, or at the order of '" +
                                 e.name + "'");
      registry().push_back(std::move(entry));
    }

    std::vector<PostprocessorEntry>
    registered_postprocessors()
    {
      std::vector<PostprocessorEntry> entries = registry();
      std::sort(entries.begin(),
                entries.end(),
                [](const auto &a, const auto &b) { return a.order < b.order; });
      return entries;
    }

    std::vector<std::string>
    registered_postprocessor_names()
    {
      std::vector<std::string> names;
      for (const auto &e : registered_postprocessors())
        names.push_back(e.name);
      return names;
    }
  } // namespace dynamics
} // namespace mbshell
