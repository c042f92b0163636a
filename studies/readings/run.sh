#!/bin/bash
# The readings of the model that the reference study leaves open
# (doc/readings.md), into results/ beside this file:
# * the static readings, contrib/studies/readings.sh: for each reading and
#   defect, static runs of prm/static-case-{I,II}.prm (spherical and
#   north-dimple branches): readings.csv, readings-case-I.png and each
#   run's parameters.prm in runs/ (about a minute);
# * the wide, deep defect's compressed step response,
#   prm/resonance-case-I-compressed-wide-deep.prm: resonance.csv,
#   spectrum.csv, parameters.prm and the figure of contrib/plot_resonance.py
#   in resonance-case-I-compressed-wide-deep/ (about 8 min on one core).
# Usage: studies/readings/run.sh [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
BUILD="$root/build" WORK="$work/static" RESULTS="$here/results" \
  "$root/contrib/studies/readings.sh" > "$work/readings.log"
name=resonance-case-I-compressed-wide-deep
sed "s#^\( *set Directory *=\).*#\1 $name#" "$root/prm/$name.prm" > "$work/$name.prm"
(cd "$work" && OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
   "$root/build/mbshell-dynamics" "$name.prm" > "$name.log")
out="$here/results/$name"
rm -rf "$out"; mkdir -p "$out"
cp "$work/$name"/{parameters.prm,resonance.csv,spectrum.csv} "$out/"
/usr/bin/python3 "$root/contrib/plot_resonance.py" "$work/$name" "$out/resonance.png" > /dev/null
echo "$here/results: $(tail -n +2 "$here/results/readings.csv" | wc -l) readings; $(tail -n 1 "$out/resonance.csv" | cut -d, -f1-5)"
