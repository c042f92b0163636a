#!/bin/bash
# Case II at 1.0 MHz, eps = 0.6, on a coarse mesh (16 shell elements, 32
# faces, T/100; prm/dynamics-case-II-1.0MHz-contact.prm otherwise): without
# a contact law (Self-contact = stop) the run stops in period 5, the
# meridian crossing itself: mbshell-sweep gives the run the status
# "contact" with the self-contact diagnosis, a contact fraction above 0 and
# the smallest gap below d_hat (exit code 3). With the barrier
# (mbshell-dynamics) it runs through contact to the end of period 6, with
# contact.csv showing the gap below d_hat and never at 0, and the energy
# budget closing to 5 % of the work in every period (2-3 % measured at
# this resolution).
set -u
exe=$1; sweep=$2; prm=$3; dir=$4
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
printf 'subsection Sweep\n  set Frequencies (MHz) = 1\nend\n' >> stop.prm
"$sweep" stop.prm > stop.log 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "FAILED: the stop sweep's exit code $rc, not 3"; tail -3 stop.log; exit 1; }
/usr/bin/python3 - <<'PY' || { cat stop/sweep.csv; exit 1; }
import csv, sys
(r,) = list(csv.DictReader(open("stop/sweep.csv")))
print("stop: status %s at %.3f periods, contact fraction %s, smallest gap %s um: %s"
      % (r["status"], float(r["stopped_at_periods"]), r["contact_fraction"], r["min_gap_um"], r["diagnosis"][:90]))
d_hat = 0.577 # um, Contact/Gap = 1 (doc/contact.md)
if not (r["status"] == "contact" and r["diagnosis"].startswith("shell self-contact")
        and 0 < float(r["contact_fraction"]) < 1 and float(r["min_gap_um"]) < d_hat):
    sys.exit("FAILED: the stopped run's row")
PY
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
budget = list(csv.DictReader(open("barrier/energy.csv")))
worst = max(abs(float(r["residual_over_work"])) for r in budget)
print("energy budget: %d periods, largest residual %.3f of the work" % (len(budget), worst))
if len(budget) != 6 or not worst < 0.05: sys.exit("FAILED: energy budget")
print("through contact: ok")
PY
