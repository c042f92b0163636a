#!/bin/bash
# Work-precision study at the swimming peak: the dimpled Case I bubble at
# 1.7 MHz, eps = 0.8 (prm/dynamics-case-I-1.7MHz-peak.prm), wall time
# against the error of the per-period speeds (periods 1..10, relative to the
# reference's largest period speed) and of the mean speed over periods
# 21..30 (when the runs are 30 periods long). Not a test. Each run is
# pinned to core $CORE (default 1) with one BLAS thread, best of $REPEATS
# (default 3); run folders go to $WORK (default /tmp/mbshell-peak-wp) and a
# finished run is not repeated, so the study resumes. $PERIODS (default 30)
# sets the length of every run but the reference, $REF_PERIODS (default
# $PERIODS) the reference's. The table goes to
# $RESULTS/work-precision-peak.csv (default doc/results), the plot to
# $FIGURES/work-precision-peak.png (default doc/figures).
#
# Usage: contrib/benchmarks/peak_work_precision.sh [name...]
#   (default: every run below; at 30 periods the fast settings (the peak
#   prm: 64 shell elements) take 4-6 min a run, the settings before about
#   50 min, the reference (T/500, 64 elements) about 11 min; doc/benchmarks.md.)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$here/build-benchmark}
work=${WORK:-/tmp/mbshell-peak-wp}
core=${CORE:-1}
repeats=${REPEATS:-3}
periods=${PERIODS:-30}
ref_periods=${REF_PERIODS:-$periods}
results=${RESULTS:-$here/doc/results}
figures=${FIGURES:-$here/doc/figures}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j2 --target mbshell-dynamics > /dev/null
mkdir -p "$work"
cd "$work"
source "$here/contrib/benchmarks/pinned_run.sh"
base=$here/prm/dynamics-case-I-1.7MHz-peak.prm

step() { # steps per period -> the two step entries
  local dt
  dt=$(/usr/bin/python3 -c "import math; print(2 * math.pi / $1)")
  echo "Time stepping/Initial step=$dt"
  echo "Time stepping/Maximum step=$dt"
}
# The solver settings of the sweep and peak prm files before the fast
# settings (GMRES on a lagged factorisation, the Winslow mesh for every
# Newton iterate to 1e-10, Newton 1e-4).
before=("Flow/Linear solver=gmres" "Flow/GMRES tolerance=1e-3"
        "Flow/Newton tolerance=1e-4"
        "Flow/Mesh motion solves=every Newton iteration"
        "Flow/Winslow tolerance=1e-10")

declare -A study
study[ref]='pinned_run ref "$base" "Forcing/Duration in periods=$ref_periods" $(step 500) "Flow/Newton tolerance=1e-8"'
study[before]='pinned_run before "$base" "Forcing/Duration in periods=$periods" "${before[@]}"'
study[fast]='pinned_run fast "$base" "Forcing/Duration in periods=$periods"'
study[fast_n4]='pinned_run fast_n4 "$base" "Forcing/Duration in periods=$periods" "Flow/Newton tolerance=1e-4"'
study[fast_n5]='pinned_run fast_n5 "$base" "Forcing/Duration in periods=$periods" "Flow/Newton tolerance=1e-5"'
study[fast_200]='pinned_run fast_200 "$base" "Forcing/Duration in periods=$periods" $(step 200)'
study[fast_150]='pinned_run fast_150 "$base" "Forcing/Duration in periods=$periods" $(step 150)'
all=(ref before fast fast_n4 fast_n5 fast_200 fast_150)
if [ $# -gt 0 ]; then run_studies "$@"; else run_studies "${all[@]}"; fi

have=()
for r in "${all[@]:1}"; do [ -f "out-$r/wall_time" ] && have+=("out-$r"); done
[ -f out-ref/wall_time ] && [ ${#have[@]} -gt 0 ] || exit 0
late=()
[ "$periods" -ge 30 ] && [ "$ref_periods" -ge 30 ] && late=(--late 21 30)
mkdir -p "$results" "$figures"
"$here/contrib/benchmarks/work_precision.py" --first 10 "${late[@]}" \
  out-ref "${have[@]}" | tee "$results/work-precision-peak.csv"
/usr/bin/python3 "$here/contrib/benchmarks/plot_work_precision.py" \
  --target-seconds 300 "$figures/work-precision-peak.png" \
  "$results/work-precision-peak.csv=dimpled Case I, 1.7 MHz, eps = 0.8, $periods periods"
