#!/bin/bash
# Case II's north-dimple branch through self-contact
# (prm/static-case-II-contact.prm), with Contact/Self-contact = stop (the
# branch ends where the poles cross) and = barrier (it goes on): builds
# mbshell if needed, runs both in WORK (default a temporary folder) and
# copies their tables, parameters.prm and shapes into results/{stop,barrier}/
# beside this file. A few seconds on one core.
# Usage: studies/static-contact/run.sh [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
for mode in stop barrier; do
  /usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" \
    "$root/prm/static-case-II-contact.prm" "$work/$mode.prm" \
    "Contact/Self-contact=$mode" "Output/Directory=$mode"
  (cd "$work" && "$root/build/mbshell-static" "$mode.prm" > "$mode.log")
  out="$here/results/$mode"
  rm -rf "$out"; mkdir -p "$out"
  cp "$work/$mode"/{parameters.prm,branches.csv,critical-points.csv} "$out/"
  cp "$work/$mode"/branch-*.csv "$work/$mode"/shape-*.csv "$out/"
  echo "$out: $(tail -n 1 "$out/branches.csv")"
done
