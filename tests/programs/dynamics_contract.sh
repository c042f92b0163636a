#!/bin/bash
# The output contract of mbshell-dynamics on the spherical demo (reduced
# model, shortened): timeseries.csv with the documented header and rows whose
# time increases and whose volume agrees with R_eq; the shell curve as VTU
# with its PVD record; the parameters used; one progress line per interval.
# A reduced solver asked for a dimpled scene is refused before anything is
# written.
set -u
exe=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
sed -e 's/Duration in periods = 3/Duration in periods = 0.5/' \
    -e 's#Directory *= .*#Directory = out#' "$prm" > short.prm
printf 'subsection Output\n  set Test mode = true\nend\n' >> short.prm
"$exe" short.prm > log 2>&1 || { cat log; fail "run failed"; }
header='t,t_us,V_over_V0,P_G_Pa,R_eq_um,z_cm_um,a0,a1,a2,a3,a4,a5,a6,F_P,F_V,dt,newton_its,linear_its,min_det'
[ "$(head -1 out/timeseries.csv)" = "$header" ] || fail "header: $(head -1 out/timeseries.csv)"
awk -F, -v R0=3.996 'NR > 1 {
    if (NR > 2 && $1 <= t) { print "time not increasing at row " NR; exit 1 }
    t = $1
    if (($5 / R0)^3 - $3 > 1e-9 || $3 - ($5 / R0)^3 > 1e-9) { print "V/V0 vs R_eq at row " NR; exit 1 }
    n++ }
  END { if (n < 50 || t < 3.14159) { print "rows " n " end " t; exit 1 } }' out/timeseries.csv || fail "time series"
[ -f out/parameters.prm ] || fail "no parameters.prm"
[ "$(grep -c '\.vtu' out/shell.pvd)" -eq 6 ] || fail "shell.pvd records: $(grep -c '\.vtu' out/shell.pvd)"
[ -f out/shell-00005.vtu ] || fail "no shell-00005.vtu"
[ "$(grep -c ' %  t = ' log)" -eq 6 ] || { cat log; fail "progress lines"; }
grep -q wall log && fail "wall time printed in test mode"
echo "contract OK"

mkdir keep; echo earlier > keep/timeseries.csv
printf 'subsection Imperfection\n  set Location = north\nend\nsubsection Model\n  set Solver = reduced\nend\nsubsection Output\n  set Directory = keep\nend\n' > bad.prm
"$exe" bad.prm > bad.log 2>&1 && fail "reduced solver on a dimpled scene accepted"
grep -q "Model/Solver" bad.log && grep -q "perfect sphere" bad.log || { cat bad.log; fail "message"; }
[ "$(cat keep/timeseries.csv)" = earlier ] && [ "$(ls keep)" = timeseries.csv ] || fail "earlier output touched"
echo "bad solver choice rejected"
echo ALL OK
