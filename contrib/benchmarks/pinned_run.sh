# Sourced by the work-precision scripts (it sets no options of its own).
#
#   pinned_run NAME BASE.prm [Section/Entry=value ...]
#
# writes NAME.prm (BASE.prm with the overrides and Output/Directory =
# out-NAME) in the current folder and runs "$build/mbshell-dynamics" on it
# pinned to core $core with one BLAS thread, $repeats times (default 1),
# keeping the smallest wall time in out-NAME/wall_time (nan if a run
# failed; its log is NAME.log). A run whose folder holds a wall_time is not
# repeated, so a study resumes after an interruption.
pinned_run() {
  local name=$1 base=$2
  shift 2
  [ -f "out-$name/wall_time" ] && return 0
  "$here/contrib/benchmarks/prm_variant.py" "$base" "$name.prm" "$@" \
    "Output/Directory=out-$name"
  local best=nan start seconds r
  for ((r = 0; r < ${repeats:-1}; ++r)); do
    start=$(date +%s.%N)
    if ! taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
         "$build/mbshell-dynamics" "$name.prm" > "$name.log" 2>&1; then
      echo "$name: failed (see $PWD/$name.log)"; tail -n 3 "$name.log"
      best=nan
      break
    fi
    seconds=$(/usr/bin/python3 -c "print($(date +%s.%N) - $start)")
    best=$(/usr/bin/python3 -c "import math; b = float('$best'); \
s = $seconds; print(s if math.isnan(b) else min(b, s))")
  done
  echo "$best" > "out-$name/wall_time"
}

#   run_studies NAME ...
#
# runs the command that the caller's associative array study holds for
# each NAME (a string evaluated with IFS set to a newline, so that a
# command substitution in it yields one word per line); an unknown NAME
# stops the script.
run_studies() {
  local name old_ifs=$IFS
  for name in "$@"; do
    [ -n "${study[$name]:-}" ] || { echo "unknown run $name"; exit 1; }
    IFS=$'\n'
    eval "${study[$name]}"
    IFS=$old_ifs
  done
}
