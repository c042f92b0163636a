#!/bin/bash
# The energy budget (energy.csv) on the Case I sphere at 1 MHz, eps = 0.5:
#  * the reduced model, 3 periods: the balance closes to 1e-4 of the work
#    in every period (its terms: the exact radial flow and the shell's
#    laws on the discrete sphere);
#  * the coupled solver on a coarse mesh, BDF2 at 50, 100 and 200 steps
#    per period, one period: the residual falls at order >= 1.8 and is
#    below 3e-3 of the work at 200; each term of the budget (work, kinetic,
#    membrane, surface and gas energy, the two dissipations) agrees with
#    the reduced model's to 3 % of the work at 200 steps, and the largest
#    difference falls at order >= 1.5.
set -u
exe=$1; base=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
common() { # directory periods
  cat "$base"
  printf 'subsection Forcing\n  set Amplitude = 0.5\n  set Duration in periods = %s\nend\n' $2
  printf 'subsection Output\n  set Directory = %s\n  set Interval in periods = 0.01\n  set Postprocessors = time series, energy budget\n  set Test mode = true\nend\n' $1
}
common reduced 3 > reduced.prm
"$exe" reduced.prm > reduced.log 2>&1 || { cat reduced.log; fail "reduced run"; }
for n in 50 100 200; do
  dt=$(/usr/bin/python3 -c "import math; print(repr(2 * math.pi / $n))")
  { common coupled$n 1
    printf 'subsection Model\n  set Solver = coupled\nend\n'
    printf 'subsection Shell\n  set Number of elements = 8\nend\n'
    printf 'subsection Mesh\n  set Outer radius = 10\n  set Interface faces = 16\n  set First cell thickness = 0.05\n  set Growth ratio = 1.3\nend\n'
    printf 'subsection Time stepping\n  set Adaptive = false\n  set Initial step = %s\n  set Maximum step = %s\n  set Breathing mode limit = false\n  set BDF order = 2\nend\n' $dt $dt
  } > coupled$n.prm
  "$exe" coupled$n.prm > coupled$n.log 2>&1 || { cat coupled$n.log; fail "coupled run at $n steps per period"; }
done
/usr/bin/python3 - <<'PY' || fail "the energy budget"
import csv, math, sys
def rows(d):
    return list(csv.DictReader(open(d + "/energy.csv")))
bad = []
reduced = rows("reduced")
if len(reduced) != 3:
    bad.append("reduced: %d rows, not 3" % len(reduced))
for r in reduced:
    print("reduced, period %s: residual/work %.2e" % (r["period"], float(r["residual_over_work"])))
    if not abs(float(r["residual_over_work"])) < 1e-4:
        bad.append("reduced period %s: residual/work %s" % (r["period"], r["residual_over_work"]))
terms = ["work_far_field_J", "d_kinetic_J", "d_membrane_J", "d_surface_J", "d_gas_J",
         "dissipation_liquid_J", "dissipation_shell_J"]
ref = reduced[0]
W = float(ref["work_far_field_J"])
residuals, differences = [], []
for n in (50, 100, 200):
    (c,) = rows("coupled%d" % n)
    residuals.append(abs(float(c["residual_over_work"])))
    d = {t: abs(float(c[t]) - float(ref[t])) / W for t in terms}
    differences.append(max(d.values()))
    print("coupled, %3d steps per period: residual/work %.2e, largest term difference %.2e of the work (%s)"
          % (n, residuals[-1], differences[-1], max(d, key=d.get)))
    if n == 200:
        bad += ["%s differs by %.3f of the work" % (t, v) for t, v in d.items() if not v < 0.03]
order = math.log2(residuals[1] / residuals[2])
term_order = math.log2(differences[1] / differences[2])
print("orders: residual %.2f, term differences %.2f" % (order, term_order))
if not order >= 1.8: bad.append("residual order %.2f" % order)
if not residuals[2] < 3e-3: bad.append("residual %.2e at 200 steps" % residuals[2])
if not term_order >= 1.5: bad.append("term difference order %.2f" % term_order)
if bad:
    sys.exit("; ".join(bad))
PY
echo "energy budget: reduced and coupled sphere balanced"
