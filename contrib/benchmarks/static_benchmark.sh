#!/bin/bash
# Static solver benchmark (not a test): prints two Markdown tables.
#  1. the building blocks (residual + Jacobian, stability, one Newton solve)
#     against the number of elements, from the static-kernels driver;
#  2. the wall time of the full Case I study against the number of elements,
#     with each located critical eps and its difference from the finest run.
# Usage: contrib/benchmarks/static_benchmark.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build-benchmark}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMBSHELL_BENCHMARKS=ON > /dev/null
cmake --build "$build" -j2 --target mbshell-static static_kernels > /dev/null
"$build/static_kernels"
echo
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for n in 16 24 32 48 64 96; do
  sed -e "s/set Number of elements *= .*/set Number of elements = $n/" \
      -e "s|set Directory *= .*|set Directory = $work/out-$n|" \
      "$here/prm/static-case-I.prm" > "$work/case-$n.prm"
  start=$(date +%s.%N)
  "$build/mbshell-static" "$work/case-$n.prm" > /dev/null
  end=$(date +%s.%N)
  echo "$n $(echo "$end - $start" | bc)" >> "$work/times"
done
PYTHONPATH="$here/contrib" /usr/bin/python3 - "$work" <<'PY'
import sys
import mbshell_results as results
work = sys.argv[1]
rows = {}
for line in open(work + "/times"):
    n, t = line.split()
    crit = results.rows(f"{work}/out-{n}/critical-points.csv")
    def first(branch, typ, mode=None):
        for c in crit:
            if c["branch"] == branch and c["type"] == typ and (mode is None or c["mode"] == mode):
                return float(c["eps"])
        return float("nan")
    rows[int(n)] = (float(t), [first("spherical", "bifurcation", "4"),
                               first("spherical", "bifurcation", "5"),
                               first("P4", "limit"),
                               first("dimple-north", "limit"),
                               first("dimple-both", "limit")])
finest = rows[max(rows)][1]
names = ["P4", "P5", "P4 limit", "north limit", "both limit"]
print("| elements | wall s | " + " | ".join(f"eps {m} (diff. to finest)" for m in names) + " |")
print("|---" * (2 + len(names)) + "|")
for n in sorted(rows):
    t, v = rows[n]
    cells = [f"{x:.6f} ({abs(x - f):.1e})" for x, f in zip(v, finest)]
    print(f"| {n} | {t:.1f} | " + " | ".join(cells) + " |")
PY
