#!/usr/bin/python3
"""Bifurcation diagram (eps against V/V0) from the branch-*.csv files of an
mbshell-static output directory: stable parts solid, unstable dashed,
critical points marked. Usage: plot_bifurcation.py OUTPUT_DIR"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results

plt = results.pyplot()


def main(directory):
    fig, ax = plt.subplots(figsize=(7, 5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, path in enumerate(sorted(glob.glob(os.path.join(directory, "branch-*.csv")))):
        name = os.path.basename(path)[len("branch-"):-len(".csv")]
        rows = results.rows(path)
        c = colours[i % len(colours)]
        # split into runs of equal stability
        start = 0
        for j in range(1, len(rows) + 1):
            if j == len(rows) or rows[j]["stable"] != rows[start]["stable"]:
                seg = rows[start:min(j + 1, len(rows))]
                ax.plot([float(r["V_over_V0"]) for r in seg],
                        [float(r["eps"]) for r in seg],
                        color=c, ls="-" if rows[start]["stable"] == "1" else "--",
                        label=name if start == 0 else None)
                start = j
    crit = os.path.join(directory, "critical-points.csv")
    if os.path.exists(crit):
        for r in results.rows(crit):
            marker = "o" if r["type"] == "bifurcation" else "s"
            ax.plot(float(r["V_over_V0"]), float(r["eps"]), marker, color="k",
                    mfc="none")
            ax.annotate("P%s" % r["mode"], (float(r["V_over_V0"]), float(r["eps"])),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("V/V0")
    ax.set_ylabel("eps = P_inf/P_st - 1")
    ax.set_title("solid: stable, dashed: unstable; o bifurcation, s limit point")
    ax.invert_xaxis()
    ax.legend(fontsize=8)
    results.finish(fig, os.path.join(directory, "bifurcation-diagram.png"),
                   dpi=130)


if __name__ == "__main__":
    main(sys.argv[1])
