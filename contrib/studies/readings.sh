#!/bin/bash
# Readings of the model that the reference study leaves open
# (doc/readings.md), measured on the static branches: for each reading and case, the
# perfect sphere's first two bifurcations (P4, P5), the folds of the
# north-dimple branch and V/V0 there at the forcing amplitude (Case I: 0.8,
# Case II: 0.6), against the reference study's Case I points. Not a test.
# Prints a Markdown table and writes $RESULTS/readings.csv (default
# studies/readings/results), and each run's parameters.prm as
# $RESULTS/runs/<run>.prm.
# The w0 entries (imperfection amplitude at the same R0/R_sph = 0.999, and
# at a fixed width theta0 = 0.3) map the two folds against the defect: where
# they merge (the cusp) the transition becomes smooth. plot_readings.py draws the Case I
# branches with the reference study's points and that fold map.
# Usage: contrib/studies/readings.sh   (about a minute)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$here/build}
work=${WORK:-/tmp/mbshell-readings}
results=${RESULTS:-$here/studies/readings/results}
mkdir -p "$work" "$results"
cd "$work"
# name | overrides (the model.md reading first)
readings=(
  "model|"
  "k-k0|Case/Bending strain lambda k - k0=false"
  "nu=0.3|Case/Bending Poisson ratio nu=0.3"
  "b=0.5|Case/Mooney-Rivlin softness b=0.5"
  "sigma=0|Case/Surface tension sigma (N/m)=0"
  "hookean-nu_m=0.5|Case/Membrane law=Hookean|Case/Membrane Poisson ratio nu_m=0.5"
  "hookean-nu_m=0.8|Case/Membrane law=Hookean|Case/Membrane Poisson ratio nu_m=0.8"
  "bending-per-current-area|Case/Bending energy per current area=true"
  "bending-per-current-area;k-k0|Case/Bending energy per current area=true|Case/Bending strain lambda k - k0=false"
  "w0=0.05|Imperfection/Amplitude w0=0.05"
  "w0=0.15|Imperfection/Amplitude w0=0.15"
  "w0=0.2|Imperfection/Amplitude w0=0.2"
  "w0=0.25|Imperfection/Amplitude w0=0.25"
  "w0=0.3|Imperfection/Amplitude w0=0.3"
  "theta0=0.3;w0=0.05|Imperfection/Width from=theta0|Imperfection/Width theta0=0.3|Imperfection/Amplitude w0=0.05"
  "theta0=0.3;w0=0.1|Imperfection/Width from=theta0|Imperfection/Width theta0=0.3|Imperfection/Amplitude w0=0.1"
  "theta0=0.3;w0=0.125|Imperfection/Width from=theta0|Imperfection/Width theta0=0.3|Imperfection/Amplitude w0=0.125"
  "theta0=0.3;w0=0.15|Imperfection/Width from=theta0|Imperfection/Width theta0=0.3|Imperfection/Amplitude w0=0.15"
  "theta0=0.3;w0=0.2|Imperfection/Width from=theta0|Imperfection/Width theta0=0.3|Imperfection/Amplitude w0=0.2"
)
echo "reading,case,eps_P4,eps_P5,first_bifurcations,north_limits,V_over_V0_at_forcing,V_over_V0_at_reference_eps,f_sf_static_MHz,f_c_static_MHz" > readings.csv
for entry in "${readings[@]}"; do
  name=${entry%%|*}; over=${entry#*|}
  for c in I II; do
    run=$name-case-$c
    args=("Study/Spherical branch=true" "Study/Number of post-buckling branches=0"
          "Study/Imperfect branches=north" "Study/Maximum eps=2"
          "Output/Directory=out-$run")
    [ "$over" != "$entry" ] && [ -n "$over" ] && IFS='|' read -r -a extra <<< "$over" && args+=("${extra[@]}")
    "$here/contrib/benchmarks/prm_variant.py" "$here/prm/static-case-$c.prm" "$run.prm" "${args[@]}" > /dev/null
    [ -f "out-$run/critical-points.csv" ] || "$build/mbshell-static" "$run.prm" > "$run.log" 2>&1 || true
    eps_f=$([ $c = I ] && echo 0.8 || echo 0.6)
    eps_step=$([ $c = I ] && echo 0.9 || echo 0.7)
    # Breathing frequencies from the branch's volume stiffness (the static
    # estimate of doc/resonance.md, within 1-2 % of the step responses):
    # stress-free (0 -> 0.1) and compressed (eps_f -> eps_f + 0.1); "n/a"
    # where the step would cross a fold.
    estimate() {
      /usr/bin/python3 "$here/contrib/resonance_static_estimate.py" "out-$run/branch-dimple-north.csv" "$1" "$2" 2>/dev/null |
        sed -n 's/.*secant f = \([0-9.]*\) MHz.*/\1/p' | grep . || echo n/a
    }
    f_sf=$(estimate 0 0.1)
    f_c=$(estimate "$eps_f" "$eps_step")
    PYTHONPATH="$here/contrib" /usr/bin/python3 - "out-$run" "$name" "$c" "$eps_f" "$f_sf" "$f_c" >> readings.csv <<'PY'
import os, sys
import mbshell_results as results
out, name, case, eps_f = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
f_sf, f_c = sys.argv[5], sys.argv[6]
def rows(f):
    p = os.path.join(out, f)
    return results.rows(p) if os.path.exists(p) else []
crit = rows("critical-points.csv")
bif = [c for c in crit if c["branch"] == "spherical" and c["type"] == "bifurcation"]
sph = {c["mode"]: float(c["eps"]) for c in bif}
first = " / ".join(f"{float(c['eps']):.4f} (P{c['mode']})" for c in bif[:2]) if bif else "none"
limits = [float(c["eps"]) for c in crit if c["branch"] == "dimple-north" and c["type"] == "limit"]
br = rows("branch-dimple-north.csv")
e = [float(r["eps"]) for r in br]; v = [float(r["V_over_V0"]) for r in br]
def v_at(eps):
    """V/V0 where the branch first reaches eps (nan if it never does)."""
    for i in range(1, len(e)):
        if (e[i - 1] - eps) * (e[i] - eps) <= 0 and e[i] != e[i - 1]:
            w = (eps - e[i - 1]) / (e[i] - e[i - 1])
            return (1 - w) * v[i - 1] + w * v[i]
    return float("nan")
x = v_at(eps_f)
# The reference study's Case I points (0.95, 0.41), (0.89, 0.80),
# (0.81, 0.91), (0.68, 1.20): this branch's V/V0 at their eps.
ref = " / ".join(f"{v_at(x):.3f}" for x in (0.41, 0.80, 0.91, 1.20)) if case == "I" else ""
lim = " / ".join(f"{l:.4f}" for l in limits) if limits else "none"
print(f"{name},{case},{sph.get('4', float('nan')):.4f},{sph.get('5', float('nan')):.4f},{first},{lim},{x:.4f},{ref},{f_sf},{f_c}")
PY
  done
done
cp readings.csv "$results/readings.csv"
# The parameters each run was made with.
rm -rf "$results/runs"; mkdir -p "$results/runs"
for f in out-*/parameters.prm; do
  run=${f%/parameters.prm}; cp "$f" "$results/runs/${run#out-}.prm"
done
/usr/bin/python3 "$here/contrib/studies/plot_readings.py" "$work" "$results/readings.csv" \
  "$results/readings-case-I.png"
PYTHONPATH="$here/contrib" /usr/bin/python3 - readings.csv <<'PY'
import sys
import mbshell_results as results
print("| reading | case | first two sphere bifurcations ε | north-dimple folds ε | V/V0 at ε = 0.8 (I) / 0.6 (II) | V/V0 at ε = 0.41 / 0.80 / 0.91 / 1.20 (reference: 0.95 / 0.89 / 0.81 / 0.68) | f_sf / f_c, static estimate (MHz) |")
print("|---|---|---|---|---|---|---|")
for r in results.rows(sys.argv[1]):
    print(f"| {r['reading']} | {r['case']} | {r['first_bifurcations']} | {r['north_limits']} | {r['V_over_V0_at_forcing']} | {r['V_over_V0_at_reference_eps']} | {r['f_sf_static_MHz']} / {r['f_c_static_MHz']} |")
PY
