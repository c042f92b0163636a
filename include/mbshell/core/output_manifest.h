#ifndef mbshell_core_output_manifest_h
#define mbshell_core_output_manifest_h

#include <string>
#include <vector>

namespace mbshell
{
  /**
   * The record of what a run wrote: every output file (and a sweep's run
   * folders) is named, before it is first written, in the file
   * `.mbshell-outputs` of the directory it lies in, one name a line. A new
   * run in that directory removes exactly what is recorded there and
   * nothing else, so a user's file beside the outputs is never deleted,
   * whatever its name (doc/failure-modes.md).
   */
  namespace output_manifest
  {
    /// The record's file name in each directory.
    inline const std::string file_name = ".mbshell-outputs";

    /**
     * Records @p path (DIRECTORY/NAME) in DIRECTORY's record unless it is
     * there already, and returns it, so that a writer says
     * `std::ofstream out(recorded(path))`. A folder is recorded as NAME/.
     * Throws WriteFailure if the record cannot be written.
     */
    const std::string &
    recorded(const std::string &path);

    /**
     * Removes what the record of @p directory lists (a recorded folder:
     * what its own record lists, then the folder if nothing else is left
     * in it) and the record itself; returns how many entries it removed.
     */
    unsigned int
    remove_recorded(const std::string &directory);

    /**
     * The entries of @p directory that look like outputs (names matching
     * @p patterns, '*' any characters) when the directory has no record:
     * outputs of a program that kept none, which a new run neither deletes
     * nor writes beside.
     */
    std::vector<std::string>
    unrecorded_outputs(const std::string              &directory,
                       const std::vector<std::string> &patterns);

    /**
     * Records the unrecorded_outputs() of @p directory (a folder as NAME/):
     * a resume continues them, so they become the run's own.
     */
    void
    adopt_unrecorded(const std::string              &directory,
                     const std::vector<std::string> &patterns);
  } // namespace output_manifest
} // namespace mbshell

#endif
