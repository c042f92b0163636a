#ifndef mbshell_dynamics_postprocessor_h
#define mbshell_dynamics_postprocessor_h

#include <mbshell/core/checkpoint.h>
#include <mbshell/postprocess/time_series.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mbshell
{
  namespace dynamics
  {
    /**
     * An observer of a dynamic run (as ASPECT's postprocessors): it is
     * told of every state (the initial one and each accepted step) and of
     * the states at the output interval. A new
     * output of a run is a new postprocessor, not a new loop. All ranks
     * call every postprocessor; one that writes a replicated quantity
     * writes on rank 0 only. A postprocessor with a state saves it in the
     * run's checkpoints, so that a resumed run continues its outputs.
     */
    class Postprocessor
    {
    public:
      virtual ~Postprocessor() = default;
      virtual void
      step(const postprocess::BubbleState & /*s*/)
      {
      }
      /// After step() of the same state; index counts the outputs from 0.
      virtual void
      output(const postprocess::BubbleState & /*s*/,
             const unsigned int /*index*/)
      {
      }
      /// After the last state of a run that reached its end (or that a
      /// postprocessor ended, below).
      virtual void
      finish()
      {
      }
      /// A termination criterion: true ends the run after this state (the
      /// same on every rank). The run then writes its checkpoint and
      /// finishes as at the end of its duration.
      virtual bool
      finished() const
      {
        return false;
      }
      /// What the postprocessor has gathered so far, into a checkpoint
      /// (rank 0), and back on resuming (every rank, after construction).
      virtual void
      save(checkpoint::Out & /*archive*/) const
      {
      }
      virtual void
      load(checkpoint::In & /*archive*/)
      {
      }
    };

    class DynamicRun;

    /**
     * A postprocessor of the standard outputs, as registered: its name, its
     * place among the others (the order in which a run calls them and
     * saves them in its checkpoints), the files it writes (names or
     * patterns with *, which a new run in the directory removes and a
     * directory without an output record is refused for), whether a run
     * wants it, and how it is made.
     */
    struct PostprocessorEntry
    {
      std::string                                                 name;
      unsigned int                                                order = 0;
      std::vector<std::string>                                    files;
      std::function<bool(const DynamicRun &)>                     wanted;
      std::function<std::unique_ptr<Postprocessor>(DynamicRun &)> create;
    };

    /// The registered postprocessors by order.
    std::vector<PostprocessorEntry>
    registered_postprocessors();

    /// Their names, by order (the default of Output/Postprocessors).
    std::vector<std::string>
    registered_postprocessor_names();

    /// Registers an entry when the library (or program) is loaded.
    struct PostprocessorRegistration
    {
      explicit PostprocessorRegistration(PostprocessorEntry entry);
    };
  } // namespace dynamics
} // namespace mbshell

/**
 * Registers the postprocessor CLASS (constructed from a DynamicRun) under
 * NAME with its ORDER, its FILES (a braced list) and the condition WANTED
 * (a callable on the const DynamicRun): one line beside the class, in the
 * manner of ASPECT_REGISTER_POSTPROCESSOR. DynamicRun::
 * add_standard_postprocessors() adds every registered one the run wants,
 * and DynamicParameters::outputs() names their files.
 */
#define MBSHELL_REGISTER_POSTPROCESSOR(CLASS, NAME, ORDER, FILES, WANTED) \
  namespace                                                               \
  {                                                                       \
    const ::mbshell::dynamics::PostprocessorRegistration                  \
      registration_of_##CLASS(::mbshell::dynamics::PostprocessorEntry{    \
        NAME,                                                             \
        ORDER,                                                            \
        std::vector<std::string> FILES,                                   \
        WANTED,                                                           \
        [](::mbshell::dynamics::DynamicRun &run)                          \
          -> std::unique_ptr<::mbshell::dynamics::Postprocessor> {        \
          return std::make_unique<CLASS>(run);                            \
        }});                                                              \
  }

#endif
