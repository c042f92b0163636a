#!/bin/bash
# Run time against error at the swimming peak: Case I, 1.7 and 1.8 MHz,
# eps = 0.8, thirty periods (prm/dynamics-case-I-1.7MHz-peak.prm and its
# variants; doc/benchmarks.md, "At the swimming peak").
# Without arguments: the table doc/results/work-precision-peak.csv and the
# figure doc/figures/work-precision-peak.png from the committed runs in
# results/ (seconds). With --runs [NAME...]: the runs made afresh, pinned,
# best of three (contrib/benchmarks/peak_work_precision.sh; hours).
# A committed run alone: mbshell-dynamics results/NAME/parameters.prm.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
if [ "${1:-}" = --runs ]; then
  shift
  exec "$root/contrib/benchmarks/peak_work_precision.sh" "$@"
fi
R=$here/results
# The reference: T/500 with 64 shell elements (within 0.25 % of 128 per
# period, doc/benchmarks.md, "The shell at 64 elements").
"$root/contrib/benchmarks/work_precision.py" --first 10 --late 21 30 \
  "$R/T500-64elements-30periods" "$R/T500-30periods" \
  "$root/doc/results/settling/case-I-f1.7MHz-30periods" \
  "$R"/T250-*30periods "$R/T200-30periods" > "$root/doc/results/work-precision-peak.csv"
/usr/bin/python3 "$root/contrib/benchmarks/plot_work_precision.py" --target-seconds 300 \
  "$root/doc/figures/work-precision-peak.png" \
  "$root/doc/results/work-precision-peak.csv=Case I, 1.7 MHz, eps = 0.8, 30 periods, vs T/500 at 64 elements"
echo "doc/results/work-precision-peak.csv, doc/figures/work-precision-peak.png"
