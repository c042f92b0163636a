#ifndef mbshell_core_kill_point_h
#define mbshell_core_kill_point_h

namespace mbshell
{
  /**
   * A moment at which a test may kill the program as a power cut or the
   * out-of-memory killer would (tests/programs/fault_injection.sh): with
   * MBSHELL_KILL_AT=NAME:N in the environment, the N-th arrival at the
   * point @p name ends the process with SIGKILL (NAME alone: the first).
   * Without the variable it costs one comparison. The points are listed in
   * doc/failure-modes.md.
   */
  void
  kill_point(const char *name);
} // namespace mbshell

#endif
