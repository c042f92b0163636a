#!/bin/bash
# Refinement study of the deep buckled state (doc/readings.md): V/V0 at eps = 1.2 on
# the north-dimple branch of Case I and Case II against the number of shell
# elements, with and without pole grading. Not a test. Prints a Markdown
# table and writes $RESULTS/deep-buckled-refinement.csv (default
# doc/results/resonance).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$here/build}
work=${WORK:-/tmp/mbshell-deep}
results=${RESULTS:-$here/doc/results/resonance}
mkdir -p "$work" "$results"
cd "$work"
echo "case,elements,pole_grading,V_over_V0_at_1.2" > deep.csv
for c in I II; do
  for n in 32 48 64 96 128 192; do
    for g in 0.6 0; do
      name=case-$c-$n-g$g
      "$here/contrib/benchmarks/prm_variant.py" "$here/prm/static-case-$c.prm" "$name.prm" \
        "Shell/Number of elements=$n" "Imperfection/Pole grading=$g" \
        "Study/Spherical branch=false" "Study/Number of post-buckling branches=0" \
        "Study/Imperfect branches=north" "Study/Maximum eps=1.3" \
        "Output/Directory=out-$name" > /dev/null
      [ -f "out-$name/branch-dimple-north.csv" ] || \
        "$build/mbshell-static" "$name.prm" > "$name.log" 2>&1
      v=$(PYTHONPATH="$here/contrib" /usr/bin/python3 - "out-$name/branch-dimple-north.csv" <<'PY'
import sys
import mbshell_results as results
rows = results.rows(sys.argv[1])
e = [float(r["eps"]) for r in rows]; v = [float(r["V_over_V0"]) for r in rows]
# the last crossing of eps = 1.2: the buckled branch after both folds
x = float("nan")
for i in range(1, len(e)):
    if (e[i - 1] - 1.2) * (e[i] - 1.2) <= 0 and e[i] != e[i - 1]:
        w = (1.2 - e[i - 1]) / (e[i] - e[i - 1]); x = (1 - w) * v[i - 1] + w * v[i]
print(f"{x:.6f}")
PY
)
      echo "$c,$n,$g,$v" >> deep.csv
    done
  done
done
cp deep.csv "$results/deep-buckled-refinement.csv"
PYTHONPATH="$here/contrib" /usr/bin/python3 - deep.csv <<'PY'
import sys
import mbshell_results as results
rows = results.rows(sys.argv[1])
print("| case | elements | V/V0 at 1.2, grading 0.6 | V/V0 at 1.2, uniform (grading 0) |")
print("|---|---|---|---|")
for c in ("I", "II"):
    for n in sorted({int(r["elements"]) for r in rows}):
        g = {r["pole_grading"]: r["V_over_V0_at_1.2"] for r in rows
             if r["case"] == c and int(r["elements"]) == n}
        print(f"| {c} | {n} | {g.get('0.6')} | {g.get('0')} |")
PY
