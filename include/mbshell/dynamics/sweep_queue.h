#ifndef mbshell_dynamics_sweep_queue_h
#define mbshell_dynamics_sweep_queue_h

#include <mpi.h>

#include <mbshell/dynamics/sweep.h>

namespace mbshell
{
  namespace dynamics
  {
    /**
     * One run of a sweep on this rank alone (MPI_COMM_SELF), with the
     * sweep's summary postprocessor and the standard ones; the failure of a
     * run is its status, kept with its row in the run's folder (run.csv).
     * On resuming (Output/resume), a run with a run.csv is read back
     * (skipped = true) unless the sweep is now longer and it finished; one
     * with a checkpoint continues from it. Interruption and write failures
     * are thrown: they stop the sweep.
     */
    SweepRow
    run_sweep_point(SweepRun r, const SweepParameters &sweep, bool &skipped);

    /// The shared index of the next run of a sweep over the ranks of
    /// MPI_COMM_WORLD: MPI_Fetch_and_op on a window of one integer on rank
    /// 0, so that a free rank takes the next run. Collective construction
    /// and destruction.
    class RunQueue
    {
    public:
      RunQueue();
      ~RunQueue();
      RunQueue(const RunQueue &) = delete;
      RunQueue &
      operator=(const RunQueue &) = delete;
      /// 0, 1, 2, ... over all ranks.
      unsigned int
      next();

    private:
      int    *counter = nullptr;
      MPI_Win window;
    };
  } // namespace dynamics
} // namespace mbshell

#endif
