#!/bin/bash
# A bad parameter file fails with a message naming the parameter, its value
# and the allowed range, exits non-zero, and writes nothing.
set -u
exe=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
mkdir out; echo earlier > out/branch-spherical.csv
fail() { echo "FAILED: $*"; exit 1; }
check() { # file expected-words...
  local prm=$1; shift
  "$exe" "$prm" > log 2>&1 && fail "$prm: exit status 0"
  for w in "$@"; do grep -q -- "$w" log || { cat log; fail "$prm: message lacks '$w'"; }; done
  [ "$(cat out/branch-spherical.csv)" = earlier ] || fail "$prm: earlier output overwritten"
  [ "$(ls out)" = branch-spherical.csv ] || fail "$prm: files written"
  echo "$prm: rejected as expected"
}
printf 'subsection Shell\n  set Number of elements = 2\nend\nsubsection Output\n  set Directory = out\nend\n' > small.prm
check small.prm "Number of elements" "Integer range 4...1024"
printf 'subsection Case\n  set Area dilatation modulus chi (N/m) = -1\nend\nsubsection Output\n  set Directory = out\nend\n' > negative.prm
check negative.prm "Area dilatation modulus chi" "-1" "1e-300...MAX_DOUBLE"
printf 'subsection Continuation\n  set Initial step = 0.5\n  set Maximum step = 0.1\nend\nsubsection Output\n  set Directory = out\nend\n' > steps.prm
check steps.prm "Initial step" "0.5" "Maximum step"
printf 'subsection Study\n  set Spherical branches = true\nend\n' > unknown.prm
check unknown.prm "No entry with name" "unknown.prm"
echo ALL OK
