#!/usr/bin/python3
"""Work-precision plot from the tables of work_precision.py.
Usage: plot_work_precision.py one-period.csv ten-periods.csv out.png"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker


def rows(path):
    try:
        with open(path) as f:
            return [r for r in csv.DictReader(f)
                    if math.isfinite(float(r["wall_s"]))]
    except OSError:
        return []


fig, axes = plt.subplots(1, 2, figsize=(13, 7.5))
for ax, path, title in zip(axes, sys.argv[1:3], ["one period", "ten periods"]):
    legend_text = []
    for k, r in enumerate(rows(path), 1):
        wall = float(r["wall_s"])
        ax.loglog(wall, float(r["u_err_rel"]), "o", color="C0",
                  label="speed error / peak speed")
        ax.loglog(wall, float(r["V_err"]), "s", color="C1",
                  label="max |V/V0 - ref|")
        for key in ("u_err_rel", "V_err"):
            ax.annotate(str(k), (wall, float(r[key])), fontsize=8,
                        xytext=(3, 3), textcoords="offset points")
        legend_text.append(f"{k}: {r['run']}")
    ax.axhline(0.02, color="C0", ls=":", lw=1)
    ax.axhline(1e-3, color="C1", ls=":", lw=1)
    if title == "ten periods":
        ax.axvline(300., color="k", ls=":", lw=1)
        ax.set_xlim(150., 500.)
        ax.set_xticks([200., 250., 300., 400.])
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=8, loc="upper right")
    ax.text(0., -0.14, "\n".join(legend_text), transform=ax.transAxes,
            fontsize=7, va="top", family="monospace")
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("error against BDF3 at T/500")
    ax.set_title(f"dimpled Case I, 0.5 MHz, eps = 0.8: {title}")
    ax.grid(True, which="both", alpha=0.3)
fig.subplots_adjust(bottom=0.33, wspace=0.25, left=0.07, right=0.98)
fig.savefig(sys.argv[3], dpi=120)
