#!/bin/bash
# Settling at the peaks: thirty periods of the Case I sweep at 1.5-1.9 MHz
# (prm/sweep-case-I-frequency-peak.prm) and of the Case II sweep at 0.8, 0.9
# and 1.1 MHz (prm/sweep-case-II-frequency-peak.prm), each on two MPI ranks,
# their results into results/case-I and results/case-II beside this file
# (contrib/studies/sweep_study.sh).
# Usage: studies/settling/run.sh I|II [WORK] | I|II --collect WORK
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
case ${1:-} in
  I | II) ;;
  *) echo "usage: $0 I|II [WORK] | I|II --collect WORK" >&2; exit 2 ;;
esac
c=$1; shift
RESULTS=results/case-$c exec "$here/../../contrib/studies/sweep_study.sh" \
  "$here/../../prm/sweep-case-$c-frequency-peak.prm" "$here" "$@"
