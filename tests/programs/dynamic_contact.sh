#!/bin/bash
# Case II at 1.0 MHz, eps = 0.6, on a coarse mesh (16 shell elements, 32
# faces, T/100; prm/dynamics-case-II-1.0MHz-contact.prm otherwise): without
# a contact law (Self-contact = stop) the run stops in period 5, the
# meridian crossing itself (exit code 3, "shell self-contact"); with the
# barrier it runs through contact to the end of period 6, with contact.csv
# showing the gap below d_hat and never at 0.
set -u
exe=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
variant() {
  /usr/bin/python3 "$(dirname "$prm")/../contrib/benchmarks/prm_variant.py" "$prm" "$1.prm" \
    "Contact/Self-contact=$1" "Output/Directory=$1" "Shell/Number of elements=16" \
    "Mesh/Interface faces=32" "Mesh/First cell thickness=0.05" \
    "Time stepping/Initial step=0.0628318530718" "Time stepping/Maximum step=0.0628318530718" \
    "Forcing/Duration in periods=6" "Output/Interval in periods=1" "Output/Test mode=true"
}
variant stop; variant barrier
"$exe" stop.prm > stop.log 2>&1; rc=$?
grep -q "shell self-contact" stop.log && [ $rc -eq 3 ] ||
  { echo "FAILED: stop mode did not end in self-contact (exit $rc)"; tail -3 stop.log; exit 1; }
echo "stop: $(grep 'self-contact' stop.log)"
"$exe" barrier.prm > barrier.log 2>&1 || { echo "FAILED: the barrier run"; tail -3 barrier.log; exit 1; }
/usr/bin/python3 - <<'PY'
import csv, sys
rows = list(csv.DictReader(open("barrier/contact.csv")))
ratio = [float(r["min_gap_over_gap"]) for r in rows]
periods = list(csv.DictReader(open("barrier/periods.csv")))
print("barrier: %d periods, %d states in contact, smallest gap %.3f d_hat"
      % (len(periods), sum(x < 1 for x in ratio), min(ratio)))
if len(periods) != 6: sys.exit("FAILED: periods")
if not any(x < 1 for x in ratio): sys.exit("FAILED: no contact")
if not min(ratio) > 0: sys.exit("FAILED: a gap of 0")
print("through contact: ok")
PY
