#!/usr/bin/python3
"""Work-precision plot from the tables of work_precision.py.
Usage: plot_work_precision.py one-period.csv ten-periods.csv out.png"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def rows(path):
    try:
        with open(path) as f:
            return [r for r in csv.DictReader(f)
                    if math.isfinite(float(r["wall_s"]))]
    except OSError:
        return []


fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
for ax, path, title in zip(axes, sys.argv[1:3], ["one period", "ten periods"]):
    for r in rows(path):
        wall = float(r["wall_s"])
        for key, marker, label in [("u_err_rel", "o", "speed error / peak speed"),
                                   ("V_err", "s", "max |V/V0 - ref|")]:
            ax.loglog(wall, float(r[key]), marker, color="C0" if key == "u_err_rel" else "C1",
                      label=label)
        ax.annotate(r["run"], (wall, float(r["u_err_rel"])), fontsize=7,
                    xytext=(3, 3), textcoords="offset points")
    ax.axhline(0.02, color="C0", ls=":", lw=1)
    ax.axhline(1e-3, color="C1", ls=":", lw=1)
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=8)
    ax.set_xlabel("wall time on one core (s)")
    ax.set_ylabel("error against BDF3 at T/500")
    ax.set_title(f"dimpled Case I, 0.5 MHz, eps = 0.8: {title}")
    ax.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[3], dpi=120)
