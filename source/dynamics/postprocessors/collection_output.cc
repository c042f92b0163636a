#include <mbshell/core/kill_point.h>
#include <mbshell/shell/shape_output.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include "collection_output.h"

namespace mbshell
{
  namespace dynamics
  {
    CollectionOutput::CollectionOutput(const DynamicRun  &run,
                                       const std::string &pvd_name)
      : run(run)
      , pvd_name(pvd_name)
    {
    }

    void
    CollectionOutput::save(checkpoint::Out &archive) const
    {
      archive << records;
    }

    void
    CollectionOutput::load(checkpoint::In &archive)
    {
      archive >> records;
    }

    void
    CollectionOutput::output(const postprocess::BubbleState &s,
                             const unsigned int              index)
    {
      records.emplace_back(s.t * run.scales().time * 1e6, write(index));
      kill_point("collection-written"); // before its PVD record
      if (run.is_root())
        shell::write_pvd(in_output_directory(run, pvd_name), records);
    }
  } // namespace dynamics
} // namespace mbshell
