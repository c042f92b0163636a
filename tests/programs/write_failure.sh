#!/bin/bash
# Write failures in the middle of a coupled run: a
# file-size limit (ulimit -f, SIGXFSZ ignored, so that a write fails as on
# a full disk) stops the run with exit status 4 and a message naming the
# file, wherever the failing write is:
# 1. a flow VTU piece (deal.II's stream; the piece is checked for its end);
# 2. the checkpoint (written through memory, no checkpoint.bin.tmp left);
# 3. a row of timeseries.csv (CsvTable);
# 4. shell.pvd, on a full device, in a resumed run.
set -u
exe=$1; prm=$2; dir=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/coarse_coupled.sh"
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
limited() { # kB name extra-settings...
  local kb=$1 name=$2; shift 2
  { cat "$prm"; coarse_coupled_settings
    printf 'subsection Output\n  set Directory = %s\nend\n' "$name"
    printf '%b' "$@"; } > $name.prm 2> /dev/null
  (trap '' XFSZ; ulimit -f $kb; "$exe" $name.prm > $name.log 2>&1)
  status=$?
  [ $status -eq 4 ] || { tail -5 $name.log; fail "$name: exit status $status, not 4"; }
  grep -q "write error: " $name.log || { tail -5 $name.log; fail "$name: no write error"; }
  echo "$name: $(grep 'write error' $name.log)"
}
limited 40 flow 'subsection Forcing\n  set Duration in periods = 0.5\nend\n'
grep -q "flow_00001" flow.log || fail "flow: the failing piece is not named"
[ -f flow/flow_00000.pvtu ] || fail "flow: the earlier flow fields are gone"
limited 100 checkpoint 'subsection Forcing\n  set Duration in periods = 0.5\nend\n'
grep -q "checkpoint/checkpoint.bin.tmp failed" checkpoint.log || fail "checkpoint: the file is not named"
[ -e checkpoint/checkpoint.bin.tmp ] && fail "checkpoint: a partial checkpoint.bin.tmp is left"
limited 40 rows 'subsection Forcing\n  set Duration in periods = 6\nend\nsubsection Output\n  set Interval in periods = 100\n  set Checkpoint interval in periods = 0\nend\n'
grep -q "cannot write rows/timeseries.csv" rows.log || fail "rows: timeseries.csv is not named"
# 4. shell.pvd on a full device (a resumed run rewrites it): deal.II's
# PVD writer throws its generic I/O error, reported with the file named.
pvd() { # duration
  { cat "$prm"; coarse_coupled_settings
    printf 'subsection Output\n  set Directory = pvd\n  set Checkpoint interval in periods = 0.25\nend\n'
    printf 'subsection Forcing\n  set Duration in periods = %s\nend\n' "$1"; } > pvd-$1.prm 2> /dev/null
}
pvd 0.5; pvd 0.75
"$exe" pvd-0.5.prm > pvd-0.5.log 2>&1 || { tail -5 pvd-0.5.log; fail "pvd: the first half"; }
ln -sf /dev/full pvd/shell.pvd
"$exe" --resume pvd-0.75.prm > pvd.log 2>&1
status=$?
[ $status -eq 4 ] || { tail -5 pvd.log; fail "pvd: exit status $status, not 4"; }
grep -q "write error: .*pvd/shell.pvd" pvd.log || { tail -5 pvd.log; fail "pvd: shell.pvd is not named"; }
echo "pvd: $(grep 'write error' pvd.log)"
echo "ALL OK"
