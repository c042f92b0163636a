#!/usr/bin/python3
"""The shell at the maximum compression and expansion of chosen periods of a
dynamic run, beside the static equilibria at +eps and -eps, from
DIR/extreme-shapes.csv and DIR/extremes.csv into DIR/extreme-shapes.png.
Each meridian is drawn about its pole midpoint, the origin of the
reference study's shape figures, and mirrored in x; the titles give
z_cm - z_mid, the centroid's offset from that origin.

    contrib/plot_shapes.py DIR [PERIOD ...]   (default: first, middle, last)
"""
import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results

plt = results.pyplot()

directory = sys.argv[1]
curves = collections.defaultdict(list)
for r in results.rows(directory + "/extreme-shapes.csv"):
    curves[(int(r["period"]), r["kind"], r["source"])].append(
        (float(r["x_um"]), float(r["z_um"])))
shapes = {(int(r["period"]), r["kind"], r["source"]): r
          for r in results.rows(directory + "/extremes.csv")}
periods = sorted({p for p, _, s in shapes if s == "dynamic"})
if not periods:
    sys.exit("no completed period in " + directory)
chosen = [int(p) for p in sys.argv[2:]] or sorted(
    {periods[0], periods[len(periods) // 2], periods[-1]})

fig, axes = plt.subplots(1, len(chosen), figsize=(4.2 * len(chosen), 4.6),
                         squeeze=False)
style = {"compression": "tab:red", "expansion": "tab:blue"}
for ax, p in zip(axes[0], chosen):
    notes = []
    for kind, colour in style.items():
        for source, period, line in (("static", 0, "--"), ("dynamic", p, "-")):
            key = (period, kind, source)
            if key not in curves:
                continue
            xz = np.array(curves[key])
            row = shapes[key]
            z_mid = float(row["z_mid_um"])
            label = "%s %s, V/V0 = %.3f" % (source, kind, float(row["V_over_V0"]))
            ax.plot(xz[:, 0], xz[:, 1] - z_mid, line, color=colour, label=label)
            ax.plot(-xz[:, 0], xz[:, 1] - z_mid, line, color=colour)
            if source == "dynamic":
                notes.append("%s t = %.2f us, z_cm - z_mid = %.3f um" % (
                    kind[:5], float(row["t_us"]),
                    float(row["z_cm_um"]) - z_mid))
    ax.set_aspect("equal")
    ax.set_xlabel("x (um)")
    ax.set_ylabel("z - z_mid (um)")
    ax.set_title("period %d\n%s" % (p, "\n".join(notes)), fontsize=8)
    ax.legend(fontsize=6, loc="lower center")
results.finish(fig, directory + "/extreme-shapes.png")
