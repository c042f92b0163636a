#!/bin/bash
# The bifurcation diagrams of Cases I and II (prm/static-case-{I,II}.prm):
# builds mbshell if needed, runs both studies in WORK (default a temporary
# folder), and copies their tables, parameters.prm and the diagrams into
# results/case-{I,II}/ beside this file. About 4 s a case on one core.
# Usage: studies/static-diagrams/run.sh [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
for c in I II; do
  sed "s#^\( *set Directory *=\).*#\1 case-$c#" "$root/prm/static-case-$c.prm" > "$work/static-case-$c.prm"
  (cd "$work" && "$root/build/mbshell-static" "static-case-$c.prm" > "case-$c.log")
  /usr/bin/python3 "$root/contrib/plot_bifurcation.py" "$work/case-$c" > /dev/null
  out="$here/results/case-$c"
  rm -rf "$out"; mkdir -p "$out"
  cp "$work/case-$c"/{parameters.prm,branches.csv,critical-points.csv,bifurcation-diagram.png} "$out/"
  cp "$work/case-$c"/branch-*.csv "$out/"
  echo "$out: $(tail -n +2 "$out/critical-points.csv" | wc -l) critical points"
done
