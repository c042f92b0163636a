#!/bin/bash
# The coupled path of mbshell-dynamics end to end: the short dimpled Case I
# prm on a coarse mesh (8 shell elements, 16 interface faces, R_inf = 10)
# for one forcing period in 40 fixed steps (44 with the prm's start-up ramp
# of four halvings, which together make the first step). Checks the files a
# user reads:
# timeseries.csv (header, rows, time order, forces after the first step),
# periods.csv (one period whose numbers agree with the time series: the
# centroid displacement, the mean speed = dz/T, the volume extremes, the
# time of maximum compression and the trapezoidal mean of F_P), and the
# shell and flow PVD records with their files; progress lines without wall
# times in test mode. Then the same run on two MPI ranks: it must finish (it
# used to hang at the first flow output), write one flow piece per rank and
# the same time series as one rank. Without the flow fields (Output/Flow
# fields = false) it writes no flow file and the same tables and shells.
set -u
exe=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
cp "$prm" short.prm
cat >> short.prm <<'PRM'
subsection Shell
  set Number of elements = 8
end
subsection Mesh
  set Outer radius         = 10
  set Interface faces      = 16
  set First cell thickness = 0.05
  set Growth ratio         = 1.3
end
subsection Forcing
  set Duration in periods = 1
end
subsection Time stepping
  set Adaptive     = false
  set Initial step = 0.15707963267948966
  set Maximum step = 0.15707963267948966
  set Breathing mode limit = false
end
subsection Output
  set Directory           = out
  set Interval in periods = 0.25
  set Test mode           = true
end
PRM
"$exe" short.prm > log 2>&1 || { cat log; fail "run failed"; }
grep -q "coupled solver: .* fluid unknowns" log || { cat log; fail "not the coupled solver"; }
header='t,t_us,V_over_V0,P_G_Pa,R_eq_um,z_cm_um,a0,a1,a2,a3,a4,a5,a6,F_P,F_V,dt,newton_its,linear_its,min_det'
[ "$(head -1 out/timeseries.csv)" = "$header" ] || fail "timeseries header: $(head -1 out/timeseries.csv)"
[ "$(tail -n +2 out/timeseries.csv | wc -l)" -eq 45 ] || fail "timeseries rows: $(tail -n +2 out/timeseries.csv | wc -l)"
awk -F, 'NR > 2 && $1 <= t { print "time not increasing at row " NR; exit 1 }
         NR > 1 { t = $1 }
         NR > 2 && $14 == 0 { print "no pressure force at row " NR; exit 1 }' \
  out/timeseries.csv || fail "time series"

pheader='period,t_start_us,t_end_us,u_mean_m_per_s,dz_cm_um,F_P_mean,F_V_mean,V_min,V_max,a2_min,a2_max,a3_min,a3_max,a4_min,a4_max,a5_min,a5_max,a6_min,a6_max,t_max_compression_us,max_volume_mismatch'
[ "$(head -1 out/periods.csv)" = "$pheader" ] || fail "periods header: $(head -1 out/periods.csv)"
[ "$(tail -n +2 out/periods.csv | wc -l)" -eq 1 ] || fail "periods rows: $(tail -n +2 out/periods.csv | wc -l)"
# The liquid mesh encloses the shell's volume: the Q2 interface against the
# B-spline curve differ by discretisation only (6e-5 on this coarse mesh).
awk -F, 'NR == 2 && !($21 > 0 && $21 < 1e-3) { print "max_volume_mismatch " $21; exit 1 }' \
  out/periods.csv || fail "volume of the liquid mesh against the shell"
# The period row against the time series (units: um, us, so dz/T is m/s).
awk -F, -v period="$(sed -n 2p out/periods.csv)" '
  function near(a, b, tol) { d = a - b; if (d < 0) d = -d; s = (a < 0 ? -a : a) + (b < 0 ? -b : b); return d <= tol * s + 1e-14 }
  NR == 2 { z0 = $6; vmin = $3; vmax = $3; tmin = $2; tp = $2; fp = $14 }
  NR > 2 { area += 0.5 * (fp + $14) * ($2 - tp); tp = $2; fp = $14
           if ($3 < vmin) { vmin = $3; tmin = $2 } if ($3 > vmax) vmax = $3 }
  NR > 1 { z1 = $6; t1 = $2 }
  END {
    split(period, p, ",")
    if (p[1] != 1 || p[2] != 0) { print "period index/start " p[1] " " p[2]; exit 1 }
    if (!near(p[3], t1, 1e-9)) { print "t_end " p[3] " vs " t1; exit 1 }
    if (!near(p[3], 2.0, 1e-9)) { print "T = " p[3] " us, not 2 us at 0.5 MHz"; exit 1 }
    if (!near(p[5], z1 - z0, 1e-7)) { print "dz " p[5] " vs " z1 - z0; exit 1 }
    if (!near(p[4], p[5] / (p[3] - p[2]), 1e-9)) { print "u_mean " p[4] " vs dz/T"; exit 1 }
    if (!near(p[8], vmin, 1e-10) || !near(p[9], vmax, 1e-10)) { print "V extremes " p[8] " " p[9] " vs " vmin " " vmax; exit 1 }
    if (!near(p[20], tmin, 1e-9)) { print "t_max_compression " p[20] " vs " tmin; exit 1 }
    if (!near(p[6], area / (p[3] - p[2]), 1e-7)) { print "F_P_mean " p[6] " vs " area / (p[3] - p[2]); exit 1 }
    if (p[5] == 0) { print "the dimpled bubble did not move"; exit 1 }
  }' out/timeseries.csv || fail "periods.csv disagrees with timeseries.csv"

for f in shell flow; do
  [ "$(grep -c 'file=' out/$f.pvd)" -eq 5 ] || fail "$f.pvd records: $(grep -c 'file=' out/$f.pvd)"
done
[ -f out/shell-00004.vtu ] || fail "no shell-00004.vtu"
[ -f out/flow_00004.pvtu ] || fail "no flow_00004.pvtu"
grep -q 'flow_00004' out/flow.pvd || fail "flow.pvd does not name flow_00004"
[ "$(grep -c ' %  t = ' log)" -eq 5 ] || { cat log; fail "progress lines"; }
grep -q wall log && fail "wall time printed in test mode"
[ -f out/parameters.prm ] || fail "no parameters.prm"
# Two ranks (mpirun refuses root unless told; CI runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
sed 's/Directory           = out/Directory = out-mpi/' short.prm > mpi.prm
timeout 300 mpirun -np 2 "$exe" mpi.prm > mpi.log 2>&1 || { cat mpi.log; fail "mpirun -np 2 failed or hung"; }
[ -f out-mpi/flow_00004.1.vtu ] || fail "no piece of rank 1"
[ "$(grep -c 'Piece' out-mpi/flow_00004.pvtu)" -eq 2 ] || fail "pvtu pieces: $(grep -c 'Piece' out-mpi/flow_00004.pvtu)"
# The physics columns (the iteration counts may differ).
cut -d, -f1-16 out/timeseries.csv > one.csv; cut -d, -f1-16 out-mpi/timeseries.csv > two.csv
numdiff -q -s ' \t\n,' -r 1e-7 -a 1e-12 one.csv two.csv > /dev/null ||
  { numdiff -s ' \t\n,' -r 1e-7 -a 1e-12 one.csv two.csv | head; fail "two ranks differ from one"; }
numdiff -q -s ' \t\n,' -r 1e-7 -a 1e-12 out/periods.csv out-mpi/periods.csv > /dev/null || fail "periods.csv differs on two ranks"
[ "$(grep -c ' %  t = ' mpi.log)" -eq 5 ] || { cat mpi.log; fail "progress lines on two ranks (printed once)"; }
# Output/Flow fields = false: no flow files, the same tables and shells.
sed 's/Directory           = out/Directory = out-no-flow/' short.prm > no-flow.prm
printf 'subsection Output\n  set Flow fields = false\nend\n' >> no-flow.prm
"$exe" no-flow.prm > no-flow.log 2>&1 || { cat no-flow.log; fail "the run without flow fields"; }
ls out-no-flow | grep -q "^flow" && fail "flow files written with Flow fields = false"
for f in timeseries.csv periods.csv shell-00004.vtu; do
  [ "$(grep -v generated out/$f)" = "$(grep -v generated out-no-flow/$f)" ] || fail "$f differs without the flow fields"
done
# Time stepping/Breathing mode limit: T/40 at 0.5 MHz is beyond what BDF3
# damps the breathing mode with (f0 dt <= 0.055, f0 = 1.94 MHz: T/71); the
# run cuts its steps to that and says so.
sed -e 's/Directory           = out/Directory = out-limited/' \
    -e 's/Breathing mode limit = false/Breathing mode limit = true/' \
    -e 's/Duration in periods = 1/Duration in periods = 0.25/' short.prm > limited.prm
"$exe" limited.prm > limited.log 2>&1 || { cat limited.log; fail "the run with the breathing-mode limit"; }
grep -q "time stepping: the steps are cut from 0.15708 to .* (T/7[01]).*BDF3" limited.log ||
  { cat limited.log; fail "no step cut announced"; }
awk -F, 'NR > 2 && $16 > 0.0886 { print "step " $16 " at row " NR; exit 1 }' out-limited/timeseries.csv ||
  fail "a step beyond the limit"
echo ALL OK
