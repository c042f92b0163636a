#!/bin/bash
# Case II's north dimple compressed through self-contact
# (prm/static-case-II-contact.prm, to eps = 5.5 and on 32 elements to be
# quick): without a contact law (Self-contact = stop) the branch ends where
# the poles cross; with the barrier it reaches eps = 5.5, stable at every
# point in contact (past the snap-through folds), and no point of it has a gap below half the barrier's gap d_hat
# (d_hat = d_eff = 3 sqrt(kb/chi) = 0.1444 R0), while the gap has fallen
# below d_hat (the barrier acted).
set -u
exe=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
for mode in stop barrier; do
  /usr/bin/python3 "$(dirname "$prm")/../contrib/benchmarks/prm_variant.py" "$prm" "$mode.prm" \
    "Contact/Self-contact=$mode" "Output/Directory=$mode" "Study/Maximum eps=5.5" \
    "Shell/Number of elements=32" "Output/Test mode=true"
  "$exe" "$mode.prm" > "$mode.log" || { echo "FAILED: the $mode study"; cat "$mode.log"; exit 1; }
done
/usr/bin/python3 - <<'PY'
import csv, sys
def fail(msg):
    print("FAILED:", msg); sys.exit(1)
R0, d_hat = 3.996, 3 * (1.852e-14 / 0.5) ** 0.5 / 3.996e-6
stop = list(csv.DictReader(open("stop/branches.csv")))[0]
print("stop:", stop["termination"])
if "poles have crossed" not in stop["termination"]: fail("stop did not end at the crossing")
barrier = list(csv.DictReader(open("barrier/branches.csv")))[0]
print("barrier:", barrier["termination"])
if barrier["termination"] != "eps > 5.5": fail("the barrier branch ended early")
rows = list(csv.DictReader(open("barrier/branch-dimple-north.csv")))
gaps = [float(r["min_gap_um"]) / R0 / d_hat for r in rows]
print("smallest gap %.3f d_hat, last point eps %s" % (min(gaps), rows[-1]["eps"]))
contact = [r for r, g in zip(rows, gaps) if g < 1.0]
if not all(r["stable"] == "1" for r in contact): fail("an unstable point in contact")
if not min(gaps) > 0.5: fail("gap %g d_hat" % min(gaps))
if not contact: fail("the barrier never acted")
print("through contact: ok")
PY
