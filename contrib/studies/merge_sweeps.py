#!/usr/bin/python3
"""Join the sweep.csv tables of several sweeps of one study (runs made as
separate sweeps, or in parts) into OUT/sweep.csv, with each run's small
tables (periods.csv, extremes.csv) in OUT/f<f>MHz-eps<eps>/, so that
contrib/plot_sweep.py OUT draws the whole study. A source is a sweep's
output directory (its runs in f*MHz-eps* folders) or a committed results
folder (periods-f<f>MHz-eps<eps>.csv beside sweep.csv). A later source's
row replaces an earlier one of the same frequency and amplitude.

    merge_sweeps.py OUT SOURCE...
"""
import csv
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

out, sources = sys.argv[1], sys.argv[2:]
rows, header = {}, None
os.makedirs(out, exist_ok=True)
for source in sources:
    table = results.sweep(source)
    with open(os.path.join(source, "sweep.csv"), newline="") as f:
        fields = next(csv.reader(f))
    # Tables of older builds lack stopped_at_periods and diagnosis: the
    # longer header is kept, their fields stay empty.
    header = header or fields
    if set(header) <= set(fields):
        header = fields
    elif not set(fields) <= set(header):
        sys.exit(source + "/sweep.csv has other columns")
    for r in table:
        key = (float(r["f_MHz"]), float(r["eps"]))
        rows[key] = r
        run = "f%sMHz-eps%s" % (r["f_MHz"], r["eps"])
        os.makedirs(os.path.join(out, run), exist_ok=True)
        for name in ("periods.csv", "extremes.csv"):
            for path in (os.path.join(source, run, name),
                         os.path.join(source, name.replace(".csv", "-" + run + ".csv"))):
                target = os.path.join(out, run, name)
                if os.path.exists(path) and not (
                        os.path.exists(target) and os.path.samefile(path, target)):
                    shutil.copy(path, target)
with open(os.path.join(out, "sweep.csv"), "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=header, restval="", lineterminator="\n")
    writer.writeheader()
    for key in sorted(rows):
        writer.writerow(rows[key])
print("%s/sweep.csv: %d runs from %d sources" % (out, len(rows), len(sources)))
