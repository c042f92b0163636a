#!/usr/bin/python3
"""Work-precision plot from the tables of work_precision.py, one panel per
table. Usage:

    plot_work_precision.py [--target-seconds S] out.png TABLE.csv=TITLE ...

Each panel draws, against the wall time, the speed error relative to the
peak period speed (u_err_rel), max |V/V0 - ref| (V_err) and, where the
table has it, the error of the late mean speed (u_late_err); dotted lines
mark 2 % and 1e-3 (and 3 % for the late mean), and S seconds if given.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

plt = results.pyplot()
import matplotlib.ticker  # noqa: E402 (after the backend is chosen)


def rows(path):
    try:
        return [r for r in results.rows(path)
                if math.isfinite(float(r["wall_s"]))]
    except OSError:
        return []


args = sys.argv[1:]
target = None
if args and args[0] == "--target-seconds":
    target, args = float(args[1]), args[2:]
if len(args) < 2:
    sys.exit(__doc__)
out, panels = args[0], [a.split("=", 1) for a in args[1:]]
series = [("u_err_rel", "o", "C0", "speed error / peak speed", 0.02),
          ("V_err", "s", "C1", "max |V/V0 - ref|", 1e-3),
          ("u_late_err", "^", "C2", "late mean speed error", 0.03)]
fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 7.5),
                         squeeze=False)
for ax, (path, title) in zip(axes[0], panels):
    legend_text = []
    table = rows(path)
    for k, r in enumerate(table, 1):
        wall = float(r["wall_s"])
        for key, marker, color, label, _ in series:
            if key in r and math.isfinite(float(r[key])):
                ax.loglog(wall, float(r[key]), marker, color=color,
                          label=label)
                ax.annotate(str(k), (wall, float(r[key])), fontsize=8,
                            xytext=(3, 3), textcoords="offset points")
        legend_text.append(f"{k}: {r['run']}")
    for key, _, color, _, level in series:
        if any(key in r and math.isfinite(float(r[key])) for r in table):
            ax.axhline(level, color=color, ls=":", lw=1)
    if target:
        ax.axvline(target, color="k", ls=":", lw=1)
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=8, loc="upper right")
    ax.text(0., -0.14, "\n".join(legend_text), transform=ax.transAxes,
            fontsize=7, va="top", family="monospace")
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("error against the reference")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
fig.subplots_adjust(bottom=0.33, wspace=0.25, left=0.07, right=0.98)
results.finish(fig, out, tight=False)
