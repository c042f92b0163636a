#!/bin/bash
# Runs a coarse Case I study and checks the output contract and the
# continuation: every branch file has the contract columns, is monotone in
# arclength, has no jump in V/V0 larger than the maximum step; the P4 and P5
# branches pass through limit points; the P4 branch runs below V/V0 = 0.6
# and ends where its poles meet (self-contact, branches.csv), and no branch
# file holds a point with crossed poles.
set -u
exe=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
"$exe" "$prm" || { echo "FAILED: the study"; exit 1; }
/usr/bin/python3 - <<'PY'
import csv, glob, sys
need = "eps,V_over_V0,stable,n_negative,min_eigenvalue,P_G_Pa,z_north_um,z_south_um".split(",")
def fail(msg):
    print("FAILED:", msg); sys.exit(1)
names = sorted(f[len("out/branch-"):-4] for f in glob.glob("out/branch-*.csv"))
print("branches:", names)
for n in ["spherical", "P4", "P5", "dimple-north", "dimple-both"]:
    if n not in names: fail("missing branch " + n)
max_step = 0.02
for n in names:
    rows = list(csv.DictReader(open("out/branch-%s.csv" % n)))
    for c in need:
        if c not in rows[0]: fail("%s lacks column %s" % (n, c))
    s = [float(r["arclength"]) for r in rows]
    v = [float(r["V_over_V0"]) for r in rows]
    if any(b <= a for a, b in zip(s, s[1:])): fail(n + " not monotone in arclength")
    jump = max(abs(b - a) for a, b in zip(v, v[1:]))
    if jump > max_step: fail("%s: V/V0 jumps by %g" % (n, jump))
    for r in rows:
        if (r["stable"] == "1") != (r["n_negative"] == "0"): fail(n + ": stable column")
    print("%-13s %4d points, largest V/V0 step %.4f" % (n, len(rows), jump))
crit = list(csv.DictReader(open("out/critical-points.csv")))
for n in ["P4", "P5"]:
    if not any(c["branch"] == n and c["type"] == "limit" for c in crit):
        fail("no limit point on " + n)
p4 = list(csv.DictReader(open("out/branch-P4.csv")))
# P4 is followed until the poles meet (self-contact, which the model has
# no law for): below V/V0 = 0.6, and no written point has crossed poles.
if float(p4[-1]["V_over_V0"]) > 0.6: fail("P4 does not reach V/V0 = 0.6")
ends = {r["branch"]: r for r in csv.DictReader(open("out/branches.csv"))}
if "self-contact" not in ends["P4"]["termination"] or "poles have crossed" not in ends["P4"]["termination"]:
    fail("P4 does not end in self-contact: " + ends["P4"]["termination"])
for n in ["spherical", "P4", "P5", "dimple-north", "dimple-both"]:
    if int(ends[n]["points"]) != len(list(csv.DictReader(open("out/branch-%s.csv" % n)))):
        fail("branches.csv: %s has another number of points than its file" % n)
    for r in csv.DictReader(open("out/branch-%s.csv" % n)):
        if float(r["z_north_um"]) <= float(r["z_south_um"]):
            fail("%s: a point with crossed poles was written (eps = %s)" % (n, r["eps"]))
for f in ["out/parameters.prm", "out/shapes-spherical.pvd", "out/shape-spherical-0.vtu",
          "out/shape-spherical-0.csv"]:
    open(f)
print("contract OK")
PY
[ $? -eq 0 ] || exit 1
# Continuation/Minimum step is enforced: with a target of 2 Newton
# iterations, at most 3, the adaptive step shrinks at every step; the
# branches must stop below the minimum step with a diagnosis (exit 3), not
# crawl to the 3000-point cap.
cp "$prm" crawl.prm
printf 'subsection Continuation\n  set Target Newton iterations = 2\n  set Maximum Newton iterations = 3\n  set Minimum step = 0.01\nend\nsubsection Output\n  set Directory = crawl\nend\n' >> crawl.prm
"$exe" crawl.prm > crawl.log 2>&1
status=$?
[ $status -eq 3 ] || { cat crawl.log; echo "FAILED: exit status $status with a step below the minimum"; exit 1; }
grep -q "the step fell below Continuation/Minimum step 0.01" crawl.log || { cat crawl.log; echo "FAILED: no minimum-step diagnosis"; exit 1; }
for f in crawl/branch-*.csv; do
  [ $(wc -l < $f) -lt 1000 ] || { echo "FAILED: $f crawled to $(wc -l < $f) lines"; exit 1; }
done
grep -q ',1,"the step fell below' crawl/branches.csv || { cat crawl/branches.csv; echo "FAILED: branches.csv lacks the termination"; exit 1; }
echo "minimum step enforced"
