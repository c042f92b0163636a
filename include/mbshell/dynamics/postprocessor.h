#ifndef mbshell_dynamics_postprocessor_h
#define mbshell_dynamics_postprocessor_h

#include <mbshell/core/checkpoint.h>
#include <mbshell/postprocess/time_series.h>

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
      /// After the last state of a run that reached its end.
      virtual void
      finish()
      {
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
  } // namespace dynamics
} // namespace mbshell

#endif
