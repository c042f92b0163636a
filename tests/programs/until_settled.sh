#!/bin/bash
# Forcing/Duration in periods = until settled (core/settling.h):
# * the Case I sphere (reduced model, so that it takes seconds) does not
#   swim, so its speed settles as soon as the rule may look: at Minimum
#   periods = 4 with k = 2; mbshell-dynamics stops there (periods.csv has
#   four rows, the last at four periods) and says so, and the sweep's row
#   says settled, stop = settled, u_settled = 0 within the floor;
# * the dimpled Case I bubble on the coarse coupled mesh with tolerances 0
#   and k = 2 never settles: it runs to Maximum periods = 4 and its row
#   says max periods; --resume with Maximum periods = 5 continues it to
#   five periods; a sweep of the settled sphere resumed with a longer
#   maximum leaves its run as it was;
# * a Minimum periods above the Maximum periods is refused, naming the
#   entry, before anything is written.
set -u
. "$(dirname "$0")/coarse_coupled.sh"
dynamics=$1; sweep=$2; sphere=$3; dimpled=$4; dir=$5
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
settling() { # minimum maximum k tolerance absolute
  printf 'subsection Forcing\n  set Duration in periods = until settled\n  subsection Settling\n'
  printf '    set Minimum periods = %s\n    set Maximum periods = %s\n    set Two-period means = %s\n' "$1" "$2" "$3"
  printf '    set Tolerance = %s\n    set Absolute tolerance (m/s) = %s\n  end\nend\n' "$4" "$5"
}
{ cat "$sphere"; settling 4 10 2 0.02 1e-6
  printf 'subsection Output\n  set Directory = sphere\n  set Test mode = true\nend\n'; } > sphere.prm
"$dynamics" sphere.prm > sphere.log 2>&1 || { cat sphere.log; fail "the sphere run"; }
[ "$(tail -n +2 sphere/periods.csv | wc -l)" -eq 4 ] || fail "sphere: $(tail -n +2 sphere/periods.csv | wc -l) periods, not 4"
grep -q "settled after 4 periods" sphere.log || fail "sphere: $(grep -i settled sphere.log)"
grep -q "until settled, at most 10 periods" sphere.log || fail "sphere: the opening line"

{ cat "$dimpled"; coarse_coupled_settings; settling 4 4 2 0 0
  printf 'subsection Output\n  set Directory = sweep\n  set Test mode = true\n  set Interval in periods = 0.5\nend\n'
  printf 'subsection Sweep\n  set Case label = I\nend\n'; } > dimpled.prm
"$sweep" dimpled.prm > dimpled.log 2>&1 || { cat dimpled.log; fail "the dimpled sweep"; }
row() { /usr/bin/python3 -c "import csv,sys; r=list(csv.DictReader(open('$1')))[0]; print(r['periods_run'], r['settled'], r['stop'])"; }
[ "$(row sweep/sweep.csv)" = "4 0 max periods" ] || fail "dimpled: $(row sweep/sweep.csv)"
sed 's/Maximum periods = 4/Maximum periods = 5/' dimpled.prm > dimpled3.prm
"$sweep" --resume dimpled3.prm > dimpled3.log 2>&1 || { cat dimpled3.log; fail "the resumed sweep"; }
[ "$(row sweep/sweep.csv)" = "5 0 max periods" ] || fail "resumed: $(row sweep/sweep.csv)"
grep -q "resuming from" dimpled3.log || fail "the dimpled run was not resumed"

{ cat "$sphere"; settling 4 10 2 0.02 1e-6
  printf 'subsection Output\n  set Directory = spheres\n  set Test mode = true\nend\n'; } > spheres.prm
"$sweep" spheres.prm > spheres.log 2>&1 || { cat spheres.log; fail "the sphere sweep"; }
/usr/bin/python3 - <<'PY' || fail "the sphere's row"
import csv
r = list(csv.DictReader(open("spheres/sweep.csv")))[0]
print(r["periods_run"], r["settled"], r["stop"], r["u_settled_m_per_s"], r["u_uncertainty_m_per_s"])
raise SystemExit(0 if r["periods_run"] == "4" and r["settled"] == "1" and r["stop"] == "settled"
                 and abs(float(r["u_settled_m_per_s"])) < 1e-6 else 1)
PY
before=$(md5sum spheres/sweep.csv | cut -d' ' -f1)
sed 's/Maximum periods = 10/Maximum periods = 12/' spheres.prm > spheres12.prm
"$sweep" --resume spheres12.prm > spheres12.log 2>&1 || { cat spheres12.log; fail "the resumed sphere sweep"; }
grep -q "resuming from" spheres12.log && fail "a settled run was continued"
[ "$(tail -n +2 spheres/f*/periods.csv | grep -c .)" -eq 4 ] || fail "the settled run's periods changed"

mkdir out; echo earlier > out/earlier.csv
{ cat "$sphere"; settling 12 10 2 0.02 1e-3
  printf 'subsection Output\n  set Directory = out\nend\n'; } > bad.prm
"$dynamics" bad.prm > bad.log 2>&1 && fail "Minimum periods > Maximum periods accepted"
grep -q "Forcing/Settling/Minimum periods" bad.log || fail "the refusal: $(cat bad.log)"
[ "$(ls out)" = earlier.csv ] || fail "the refused run wrote into out"
echo "until_settled: ok"
