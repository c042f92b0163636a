#!/bin/bash
# Two builds side by side on one prm file (not a test): the runs of OLD and
# NEW alternate on one core ($CORE, default 1) with one BLAS thread, $REPEATS
# times each (default 3), so both see the same machine; prints the best wall
# time of each, the timer sections of its best run, and how far the two
# runs' periods.csv and timeseries.csv differ (the largest relative
# difference of any number in them). With $RESUME_FROM set to a run folder,
# every run starts from a copy of it with --resume (a segment from its
# checkpoint; RUN.prm then sets the Duration in periods to reach).
#
# Usage: contrib/benchmarks/compare_builds.sh OLD_BIN_DIR NEW_BIN_DIR RUN.prm
#   (a BIN_DIR holds mbshell-dynamics and, if it is a copy, libmbshell.so;
#   run folders go to $WORK, default a temporary folder, kept if $WORK is
#   set.)
set -euo pipefail
[ $# -eq 3 ] || { sed -n 2,14p "$0"; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
old=$(cd "$1" && pwd) new=$(cd "$2" && pwd) prm=$(cd "$(dirname "$3")" && pwd)/$(basename "$3")
core=${CORE:-1}
repeats=${REPEATS:-3}
if [ -n "${WORK:-}" ]; then mkdir -p "$WORK"; work=$WORK
else work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
cd "$work"
echo "core $core: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for b in old new; do
  "$here/contrib/benchmarks/prm_variant.py" "$prm" "$b.prm" "Output/Directory=out-$b"
done
declare -A best=([old]=inf [new]=inf)
for ((r = 0; r < repeats; ++r)); do
  for b in old new; do
    bin=${!b}
    resume=()
    if [ -n "${RESUME_FROM:-}" ]; then
      rm -rf "out-$b"; cp -a "$RESUME_FROM" "out-$b"; resume=(--resume)
    fi
    start=$(date +%s.%N)
    taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
      LD_LIBRARY_PATH="$bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
      "$bin/mbshell-dynamics" "${resume[@]}" "$b.prm" > "$b-$r.log" 2>&1 ||
      { echo "$b run $r failed: $work/$b-$r.log"; exit 1; }
    s=$(/usr/bin/python3 -c "print($(date +%s.%N) - $start)")
    if /usr/bin/python3 -c "import sys; sys.exit(0 if $s < float('${best[$b]}') else 1)"; then
      best[$b]=$s
      cp "$b-$r.log" "$b-best.log"
    fi
    echo "$b run $r: $s s"
  done
done
for b in old new; do
  printf '\n%s (%s): best of %d %.2f s\n' "$b" "${!b}" "$repeats" "${best[$b]}"
  grep -E '^\| [a-z]' "$b-best.log" | grep -v Section || true
  grep -E '^work:' "$b-best.log" || true
done
for f in periods.csv timeseries.csv; do
  /usr/bin/python3 - "out-old/$f" "out-new/$f" <<'EOF'
import sys
a, b = (open(f).read().split() for f in sys.argv[1:])
worst = 0.
for la, lb in zip(a[1:], b[1:]):
    for x, y in zip(la.split(","), lb.split(",")):
        x, y = float(x), float(y)
        worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
name = sys.argv[1].split("/")[-1]
print(f"{name}: {len(a) - 1} rows (old), {len(b) - 1} (new), "
      f"largest relative difference {worst:.3g}")
EOF
done
