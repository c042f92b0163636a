#ifndef mbshell_dynamics_checkpoint_identity_h
#define mbshell_dynamics_checkpoint_identity_h

// Private to source/dynamics: the identity a dynamic run's checkpoint
// carries, and its check on resuming (checkpoint_identity.cc).

#include <mbshell/core/checkpoint.h>
#include <mbshell/dynamics/dynamic_parameters.h>

#include <mpi.h>

#include <string>

namespace mbshell
{
  namespace dynamics
  {
    namespace checkpoint_identity
    {
      /// The format tag a checkpoint is written with.
      extern const std::string format;

      /// The parameter file as a run with these parameters reads it, but
      /// for the entries a resumed run may change (ShortPRM text).
      std::string
      identity_of(DynamicParameters p);

      /// Reads a checkpoint's format, identity and rank count, and throws
      /// unless a run of this identity on comm may continue it; returns
      /// the format.
      std::string
      check_header(checkpoint::In    &archive,
                   const std::string &file,
                   const std::string &identity,
                   MPI_Comm           comm);
    } // namespace checkpoint_identity
  }   // namespace dynamics
} // namespace mbshell

#endif
