#!/usr/bin/python3
"""Case I north-dimple branches of each reading with the reference study's
points, and the folds against the imperfection amplitude w0.

Usage: plot_readings.py work-dir readings.csv out.png
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

plt = results.pyplot()

# The reference study's Case I one-dimple branch (V/V0, eps), doc/readings.md.
REFERENCE = [(0.99, 0.01), (0.95, 0.41), (0.89, 0.80), (0.81, 0.91), (0.68, 1.20)]


def branch(path):
    rows = results.rows(path)
    return [float(r["eps"]) for r in rows], [float(r["V_over_V0"]) for r in rows]


def main():
    work, table, png = sys.argv[1:4]
    readings = results.rows(table)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.5))
    for k, r in enumerate(x for x in readings if x["case"] == "I"):
        name = r["reading"]
        path = os.path.join(work, f"out-{name}-case-I", "branch-dimple-north.csv")
        if not os.path.exists(path) or "w0=" in name:
            continue
        e, v = branch(path)
        ax1.plot(e, v, lw=1.2, label=name, color=f"C{k}")
    ax1.plot([p[1] for p in REFERENCE], [p[0] for p in REFERENCE], "ks",
             label="reference study", ms=6)
    ax1.set_xlabel("eps")
    ax1.set_ylabel("V/V0")
    ax1.set_xlim(0, 1.4)
    ax1.set_ylim(0.6, 1.02)
    ax1.set_title("Case I, north dimple (w0 = 0.1): readings")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    families = (("R0/R_sph = 0.999", lambda n: 0.1 if n == "model" else
                 float(n[3:]) if n.startswith("w0=") else None),
                ("theta0 = 0.3", lambda n: float(n.split("w0=")[1])
                 if n.startswith("theta0=0.3;") else None))
    for (case, marker), (family, w0_of) in [(c, f) for c in (("I", "o"), ("II", "^"))
                                            for f in families]:
        pts = []
        for r in readings:
            if r["case"] != case:
                continue
            w0 = w0_of(r["reading"])
            if w0 is None:
                continue
            folds = [] if r["north_limits"] == "none" else [
                float(x) for x in r["north_limits"].split(" / ")]
            pts.append((w0, folds))
        pts.sort()
        for i in range(2):
            xs = [w for w, f in pts if len(f) > i]
            ys = [f[i] for w, f in pts if len(f) > i]
            ax2.plot(xs, ys, marker=marker, ls="-" if i == 0 else "--",
                     label=f"Case {case}, {family}: {'upper' if i == 0 else 'lower'} fold")
        none = [w for w, f in pts if not f]
        if none:
            ax2.plot(none, [0.5] * len(none), marker="x", ls="", color="k",
                     label=f"Case {case}, {family}: no fold (smooth)")
    ax2.axhline(0.8, color="C3", lw=0.8, ls=":", label="reference: Case I transition near 0.8")
    ax2.set_xlabel("imperfection amplitude w0")
    ax2.set_ylabel("eps of the folds")
    ax2.set_title("folds of the north-dimple branch against w0")
    ax2.legend(fontsize=7)
    ax2.grid(alpha=0.3)
    results.finish(fig, png, dpi=110)


if __name__ == "__main__":
    main()
