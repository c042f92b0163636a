#!/bin/bash
# The Case I north dimple fitted to the reference study's static points
# (prm/static-case-I-defect-fit.prm): builds mbshell if needed, runs the
# static study in WORK (default a temporary folder), and copies the fit,
# the fitted defect's north branch, its parameters.prm and the figure into
# results/ beside this file. About half a minute on one core.
# Usage: studies/defect-fit/run.sh [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
sed "s#^\( *set Directory *=\).*#\1 fit#" "$root/prm/static-case-I-defect-fit.prm" > "$work/fit.prm"
(cd "$work" && "$root/build/mbshell-static" fit.prm > fit.log)
out="$here/results"
rm -rf "$out"; mkdir -p "$out"
cp "$work/fit"/{parameters.prm,defect-fit.csv,defect-fit-points.csv,branch-dimple-north.csv,critical-points.csv} "$out/"
cp "$work/fit.log" "$out/log.txt"
/usr/bin/python3 "$root/contrib/studies/plot_defect_fit.py" "$out" \
  "$root/studies/static-diagrams/results/case-I/branch-dimple-north.csv" "$out/defect-fit-case-I.png"
grep 'defect fit' "$out/log.txt"
