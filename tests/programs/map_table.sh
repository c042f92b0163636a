#!/bin/bash
# contrib/studies/map_table.py on a sweep table made by hand, one row per
# case of the status rule of doc/operating-map.md:
# * an ok run with V_max = 1.5 and a largest area stretch of 1.04: ok, not
#   ruptured (4 % < 5 %);
# * an ok run with a largest area stretch of 1.06: ok, ruptured;
# * an ok run with V_max = 8.5 (R_max > 2 R0): collapse;
# * runs whose own status is contact, mesh or solver failure keep it;
# * a 27-column row of an earlier build: ruptured is nan.
# Every row is in map.csv with the shell's chi and k_b from the sweep's
# parameters.prm, and the contour figure is drawn.
# map-vs-dense.csv, against a hand-made repository (ROOT: its
# prm/sweep-case-I-frequency.prm and dense sweeps' settled-speeds.csv):
# of the Case I rows only those at the dense sweeps' eps = 0.8, shell and
# defect and at a frequency they ran are compared, 1.7 MHz agreeing within
# the uncertainties (|0.86 - 0.85| <= 0.002 + 0.01), 1.9 MHz not (|-0.3| vs
# 0.2) but within them and its drift (0.4 m/s), 1.5 MHz (map ok, dense
# contact) not compared and of another status; eps = 0.6, a frequency the
# dense sweeps did not run, another defect (w0 = 0.2), another shell
# (chi = 1) and a shell grid's run are left out.
set -u
script=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir/results/case-X" "$dir/results/case-Y" "$dir/results/case-I" \
  "$dir/results/design-I" "$dir/root/prm" "$dir/root/studies/defects/results"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
printf 'subsection Case\n  set Area dilatation modulus chi (N/m) = 2 # default: 1\n  set Bending modulus kb (N m) = 7.4e-14\nend\n' \
  | tee results/case-X/parameters.prm > results/case-Y/parameters.prm
head='case,f_MHz,eps,periods_run,u_mean_m_per_s,u_std_m_per_s,u_last_m_per_s,z_total_um,V_min,V_max,max_abs_a2,max_abs_a3,max_abs_a4,max_abs_a5,max_abs_a6,dominant_mode,buckled,status,stopped_at_periods,wall_s,contact_fraction,min_gap_um,settled,stop,u_settled_m_per_s,u_uncertainty_m_per_s'
row() { # f eps V_max status stop u area_max diagnosis
  echo "X,$1,$2,20,$6,0,$6,1,0.6,$3,0.1,0.1,0,0,0,2,1,$4,20,1,0,1,1,$5,$6,0.001,0.9,$7,\"$8\""
}
{ echo "$head,min_area_stretch,max_area_stretch,diagnosis"
  row 1.0 0.4 1.5 ok settled 0.2 1.04 ""
  row 1.2 0.4 1.6 ok settled 0.5 1.06 ""
  row 1.0 0.8 8.5 ok settled 0.3 1.9 ""
  row 1.2 0.8 1.9 contact failed 0.6 1.3 "shell self-contact, at t = 1"
  row 1.4 0.4 1.5 mesh failed 0.1 1.2 "mesh motion: a cell is about to fold"
  row 1.4 0.8 1.5 "solver failure" failed 0.1 1.2 "Newton did not converge"
} > results/case-X/sweep.csv
{ echo "$head,diagnosis"; echo "Y,1,0.5,20,0.1,0,0.1,1,0.6,1.5,0.1,0.1,0,0,0,2,1,ok,20,1,0,1,1,settled,0.1,0.001,\"\""; } \
  > results/case-Y/sweep.csv
# Its run's two-period means rise by 0.1 m/s each over ten periods: a drift of 0.4 m/s across them.
mkdir -p results/case-Y/f1MHz-eps0.5
periods() { # the speed of period i as an awk expression
  echo "period,u_mean_m_per_s,V_min,a2_min,a2_max,a3_min,a3_max,a4_min,a4_max,a5_min,a5_max,a6_min,a6_max"
  awk "BEGIN { for (i = 1; i <= 10; ++i) print i \",\" ($1) \",0.6,0,0.1,0,0.1,0,0,0,0,0,0\" }"
}
periods "int((i + 1) / 2) / 10" > results/case-Y/f1MHz-eps0.5/periods.csv
shell() { printf 'subsection Case\n  set Area dilatation modulus chi (N/m) = %s\n  set Bending modulus kb (N m) = 3e-14\nend\n' "$1"; }
defect() { printf 'subsection Imperfection\n  # the depth\n  set Amplitude w0    = %s # default: 0.1\n  set Profile = exponential\nend\n' "$1"; }
{ shell 0.5; defect 0.1; } > root/prm/sweep-case-I-frequency.prm
{ shell 0.5; defect 0.1; echo "subsection Sweep"; echo "  set Mode = grid"; echo "end"; } > results/case-I/parameters.prm
{ shell 1; defect 0.1; } > results/design-I/parameters.prm
printf 'case,defect,f_MHz,periods,u_settled_m_per_s,u_uncertainty_m_per_s,settled,status,V_min,modes\nI,literal,1.7,30,0.85,0.01,1,ok,0.5,4/5\nI,literal,1.9,30,0.2,0.01,0,ok,0.6,4/5\nI,cusp,1.5,30,0.4,0.01,1,ok,0.6,4/5\nI,literal,1.5,30,0.4,0.01,0,contact,0.6,4/5\n' \
  > root/studies/defects/results/settled-speeds.csv
# The 1.9 MHz runs, map and dense, with their periods: the map's two-period
# means rise by 0.1 m/s each (a drift of 0.4 m/s), the dense run's stay.
dense_runs=root/studies/frequency-sweep-case-I/results
mkdir -p results/case-I/f1.9MHz-eps0.8 $dense_runs/f1.9MHz-eps0.8
printf 'f_MHz,eps,periods_run\n1.9,0.8,30\n' > $dense_runs/sweep.csv
cp results/case-Y/f1MHz-eps0.5/periods.csv results/case-I/f1.9MHz-eps0.8/
periods 0.2 > $dense_runs/f1.9MHz-eps0.8/periods.csv
{ echo "$head,min_area_stretch,max_area_stretch,diagnosis"
  row 1.7 0.8 1.5 ok settled 0.86 1.3 "" | sed 's/^X/I/'
  row 1.9 0.8 1.5 ok settled -0.3 1.3 "" | sed 's/^X/I/'
  row 1.7 0.6 1.5 ok settled 0.5 1.3 "" | sed 's/^X/I/'
  row 1.5 0.8 1.5 ok settled 0.4 1.3 "" | sed 's/^X/I/'
} > results/case-I/sweep.csv
{ echo "$head,min_area_stretch,max_area_stretch,diagnosis"
  row 1.7 0.8 1.5 ok settled 0.1 1.3 "" | sed 's/^X/I/'; } > results/design-I/sweep.csv
# A 4 x 3 grid: its fastest run (3, 0.2) has a contact run beside it; the
# fastest with ok runs on its four sides is (2, 0.2).
mkdir -p results/case-Z; cp results/case-X/parameters.prm results/case-Z/
{ echo "$head,min_area_stretch,max_area_stretch,diagnosis"
  for f in 1 2 3 4; do for e in 0.1 0.2 0.3; do
    case $f-$e in 3-0.2) u=0.9 s=ok ;; 2-0.2) u=0.5 s=ok ;; 4-0.2) u=0.1 s=contact ;; *) u=0.1 s=ok ;; esac
    row $f $e 1.5 $s settled $u 1.1 "" | sed 's/^X/Z/'
  done; done; } > results/case-Z/sweep.csv
# An extension of its run at (1, 0.1), which reaches contact: it replaces
# the map's row in fastest.csv, drives.csv and the figure.
mkdir -p results/extend-Z-eps0.1; cp results/case-X/parameters.prm results/extend-Z-eps0.1/
{ echo "$head,min_area_stretch,max_area_stretch,diagnosis"
  row 1 0.1 1.5 contact failed 0.1 1.1 "shell self-contact" | sed 's/^X/Z/'; } > results/extend-Z-eps0.1/sweep.csv
mkdir -p results/case-I-cusp
{ shell 0.5; defect 0.2; } > results/case-I-cusp/parameters.prm
cp results/design-I/sweep.csv results/case-I-cusp/
# A shell grid's run with the dense sweeps' shell and defect: not compared.
mkdir -p results/design-I-reference
cp results/case-I/parameters.prm results/design-I/sweep.csv results/design-I-reference/
/usr/bin/python3 "$script" . root > map.log 2>&1 || { cat map.log; fail "map_table.py"; }
/usr/bin/python3 - <<'PY' || fail "map.csv"
import csv
rows = list(csv.DictReader(open("results/map.csv")))
got = [(r["case"], r["f_MHz"], r["eps"], r["status"], r["ruptured"], r["chi_N_per_m"], r["kb_N_m"]) for r in rows
       if r["case"] not in ("I", "Z")]
assert [(r["sweep"], r["status"]) for r in rows if r["case"] == "Z" and (r["f_MHz"], r["eps"]) == ("1", "0.1")] == \
    [("case-Z", "ok"), ("extend-Z-eps0.1", "contact")], "the map's run and its extension"
want = [("X", "1.0", "0.4", "ok", "0", "2", "7.4e-14"), ("X", "1.2", "0.4", "ok", "1", "2", "7.4e-14"),
        ("X", "1.0", "0.8", "collapse", "1", "2", "7.4e-14"), ("X", "1.2", "0.8", "contact", "1", "2", "7.4e-14"),
        ("X", "1.4", "0.4", "mesh", "1", "2", "7.4e-14"), ("X", "1.4", "0.8", "solver failure", "1", "2", "7.4e-14"),
        ("Y", "1", "0.5", "ok", "nan", "2", "7.4e-14")]
assert got == want, "\n".join(map(str, got))
assert all(r[c] != "" for r in rows for c in ("periods_run", "u_settled_m_per_s", "u_uncertainty_m_per_s", "settled"))
contact = [r for r in rows if r["case"] == "X"][3]
assert contact["diagnosis"] == "shell self-contact, at t = 1", contact["diagnosis"]
assert [(r["sweep"], r["f_MHz"], r["eps"]) for r in rows if r["case"] == "I"] == \
    [("case-I", "1.7", "0.8"), ("case-I", "1.9", "0.8"), ("case-I", "1.7", "0.6"), ("case-I", "1.5", "0.8"),
     ("case-I-cusp", "1.7", "0.8"), ("design-I", "1.7", "0.8"), ("design-I-reference", "1.7", "0.8")]
assert [r["u_drift_m_per_s"] for r in rows if r["case"] == "Y"] == ["0.4"], "the drift"
assert all(r["u_drift_m_per_s"] == "" for r in rows if r["case"] == "X"), "a drift without periods.csv"
print("map.csv: %d rows as the rule says" % len(rows))
against = list(csv.DictReader(open("results/map-vs-dense.csv")))
assert [r["sweep"] for r in against] == ["case-I"] * 3, [r["sweep"] for r in against]
got = [(r["f_MHz"], r["eps"], r["map_u_m_per_s"], r["dense_u_m_per_s"], r["within_uncertainties"],
        r["within_uncertainties_and_drifts"], r["same_status"]) for r in against]
assert got == [("1.7", "0.8", "0.86", "0.85", "1", "", "1"), ("1.9", "0.8", "0.3", "0.2", "0", "1", "1"),
               ("1.5", "0.8", "0.4", "0.4", "", "", "0")], got
print("map-vs-dense.csv: the two comparable runs, and a run beside a contact run")
fastest = list(csv.DictReader(open("results/fastest.csv")))
got = [(r["sweep"], r["eps"], r["runs"], r["ok"], r["f_fastest_MHz"]) for r in fastest if r["sweep"] == "case-I"]
assert got == [("case-I", "0.6", "1", "1", "1.7"), ("case-I", "0.8", "3", "3", "1.7")], got
assert {r["sweep"] for r in fastest} == {"case-I", "case-X", "case-Y", "case-Z"}, "fastest.csv: not the map sweeps"
got = [(r["eps"], r["ok"], r["contact"]) for r in fastest if r["sweep"] == "case-Z"]
assert got == [("0.1", "3", "1"), ("0.2", "3", "1"), ("0.3", "4", "0")], got
print("fastest.csv: per map sweep and amplitude")
drives = [(r["sweep"], r["drive"], r["f_MHz"], r["eps"]) for r in csv.DictReader(open("results/drives.csv"))]
assert [d for d in drives if d[0] == "case-Z"] == [("case-Z", "fastest ok", "3", "0.2"),
                                                   ("case-Z", "fastest ok inside", "2", "0.2")], drives
assert ("case-X", "fastest ok", "1.2", "0.4") in drives, drives
assert not [d for d in drives if d[0] == "design-I" or d[:2] == ("case-X", "fastest ok inside")], drives
print("drives.csv: the fastest ok run, and the fastest with ok grid neighbours")
PY
[ -s results/map-case-X.png ] && [ -s results/map-case-Y.png ] && [ -s results/map-case-I.png ] ||
  fail "the figures"
echo "map_table: ok"
