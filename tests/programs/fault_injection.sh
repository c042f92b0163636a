#!/bin/bash
# A run killed (SIGKILL: no handler, no checkpoint of its own) at 20
# moments across its set-up, its steps and its writes, then recovered as a
# user would (--resume if a checkpoint is there, else the run again), ends
# with the same files as the uninterrupted run: every output byte for byte
# (the date line of deal.II's VTU/PVD files aside), the same set of files,
# the same record of outputs. The moments:
# * 12 named points (MBSHELL_KILL_AT, doc/failure-modes.md): after
#   parameters.prm, between a checkpoint's temporary file and its rename,
#   after the rename and before the tables go on (also after the last
#   checkpoint, before the final outputs), after table rows, between a
#   shape or flow file and its PVD record;
# * 8 moments drawn at random (fixed seed) over 90 % of the uninterrupted
#   run's wall time.
# The coupled solver on the coarse mesh with the direct solver, so that a
# resumed run repeats the uninterrupted one exactly.
set -u
. "$(dirname "$0")/coarse_coupled.sh"
dyn=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
run_prm() { # directory
  cat "$prm"
  coarse_coupled_settings
  printf 'subsection Flow\n  set Linear solver = direct\nend\n'
  printf 'subsection Forcing\n  set Duration in periods = 0.5\nend\n'
  printf 'subsection Output\n  set Directory = %s\n  set Interval in periods = 0.125\n  set Checkpoint interval in periods = 0.125\n  set Test mode = true\nend\n' "$1"
}
# The outputs of a run folder, one "name checksum" line each (the date line
# of the VTU and PVD files left out, and parameters.prm's Output/Directory:
# the folders' names have one length, so the file's alignment is the same),
# and its record of outputs, sorted.
fingerprint() { # directory
  (cd "$1" && for f in $(ls | sort); do
     echo "$f $(grep -av "generated\|set Directory " "$f" | md5sum | cut -d' ' -f1)"
   done
   echo "record: $(sort -u .mbshell-outputs | md5sum | cut -d' ' -f1)")
}
first_difference() { # reference directory
  diff <(fingerprint "$1") <(fingerprint "$2") | head -4
}

run_prm run-00 > run-00.prm
start=$(date +%s%N)
"$dyn" run-00.prm > run-00.log 2>&1 || { cat run-00.log; fail "uninterrupted run"; }
wall=$(awk -v a=$start -v b=$(date +%s%N) 'BEGIN { printf "%.2f", (b - a) / 1e9 }')
fingerprint run-00 > run-00.md5
echo "uninterrupted run: $(grep -c . run-00.md5) files, $wall s"

RANDOM=2026
moments="parameters-written checkpoint-temporary:1 checkpoint-temporary:4
  checkpoint-renamed:1 checkpoint-renamed:2 checkpoint-renamed:4
  row-written:1 row-written:30 row-written:47
  collection-written:1 collection-written:4 collection-written:9"
for i in $(seq 1 8); do
  moments="$moments after:$(awk -v w=$wall -v r=$RANDOM 'BEGIN { printf "%.2f", 0.9 * w * r / 32767 }')"
done
n=0
for moment in $moments; do
  n=$((n + 1))
  name=$(printf "run-%02d" $n)
  run_prm $name > $name.prm
  case $moment in
    after:*)
      "$dyn" $name.prm > $name.log 2>&1 &
      pid=$!
      sleep "${moment#after:}"
      kill -KILL $pid 2>/dev/null
      wait $pid
      status=$?
      [ $status -eq 0 ] && echo "(the run ended before the kill at ${moment#after:} s)" ;;
    *)
      MBSHELL_KILL_AT=$moment "$dyn" $name.prm > $name.log 2>&1
      status=$?
      [ $status -eq 137 ] || { cat $name.log; fail "$moment: not killed there (exit status $status)"; } ;;
  esac
  if [ -f $name/checkpoint.bin ]; then
    how="--resume"
    "$dyn" --resume $name.prm > $name-recovered.log 2>&1 || { cat $name-recovered.log; fail "$moment: the resume failed"; }
  else
    how="run again"
    "$dyn" $name.prm > $name-recovered.log 2>&1 || { cat $name-recovered.log; fail "$moment: the new run failed"; }
  fi
  difference=$(first_difference run-00 $name)
  [ -z "$difference" ] || fail "killed at $moment (status $status), recovered by $how: the files differ from the uninterrupted run's:
$difference"
  echo "killed at $moment (status $status), recovered by $how: the same $(grep -c . run-00.md5) files"
done
