#!/bin/bash
# contrib/studies/mode_spectra.py on a synthetic timeseries.csv with known
# lines: V/V0 at the drive f = 1.8 MHz (amplitude 0.05), a2 at f/2 (0.1),
# a6 at 2.5 f (0.02), the other modes still, and the steps halved over the
# first microsecond (the start-up's halvings, filled by the resampling).
# Over 10 periods from t = 1 us the peaks must come out within 1 % of the
# resolution f/10 in frequency and 2 % in amplitude; a record shorter than
# 16 samples is refused.
set -u
script=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir/run"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
/usr/bin/python3 - <<'PY'
import math
f = 1.8
with open("run/timeseries.csv", "w") as o:
    o.write("t,t_us,V_over_V0,a2,a3,a4,a5,a6\n")
    t, dt = 0.0, 1 / (250 * f)
    while t <= 1 + 10 / f + 1e-12:
        o.write("%.12g,%.12g,%.12g,%.12g,0,0,0,%.12g\n" % (
            t, t, 1 + 0.05 * math.sin(2 * math.pi * f * t), 0.1 * math.cos(math.pi * f * t),
            0.02 * math.sin(2 * math.pi * 2.5 * f * t + 0.3)))
        t += dt / 4 if t < 1 else dt
PY
/usr/bin/python3 "$script" run 1.8 1 6 spectra.csv > peaks.txt || fail "the script: $(cat peaks.txt)"
cat peaks.txt
/usr/bin/python3 - <<'PY' || fail "the peaks"
import csv
expect = {"V_over_V0": (1.8, 0.05), "a2": (0.9, 0.1), "a6": (4.5, 0.02)}
peaks = {}
for line in open("peaks.txt"):
    name, rest = line.split(":", 1)
    first = rest.split(",")[0].split()
    if first:
        peaks[name] = (float(first[0]), float(first[-1]))
ok = True
for name, (f, a) in expect.items():
    got = peaks.get(name)
    if not got or abs(got[0] - f) > 0.01 * 0.18 or abs(got[1] - a) > 0.02 * a:
        print("%s: expected %g MHz, %g; got %s" % (name, f, a, got)); ok = False
rows = list(csv.DictReader(open("spectra.csv")))
if abs(float(rows[-1]["f_MHz"]) - 6) > 0.03 or abs(float(rows[10]["f_over_fref"]) * 1.8 - float(rows[10]["f_MHz"])) > 1e-9:
    print("spectra.csv: its frequency columns"); ok = False
if max(float(r["a3"]) for r in rows) > 1e-12:
    print("a3 is still but has a spectrum"); ok = False
raise SystemExit(0 if ok else 1)
PY
head -n 10 run/timeseries.csv > short.csv && mkdir -p short && mv short.csv short/timeseries.csv
/usr/bin/python3 "$script" short 1.8 0 6 s.csv > short.log 2>&1 && fail "a 9-sample record was accepted"
grep -q "only 9 samples" short.log || fail "the refusal: $(cat short.log)"
echo "mode_spectra: ok"
