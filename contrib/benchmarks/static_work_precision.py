#!/usr/bin/python3
"""Errors of the critical points of static studies against a reference.

Usage: static_work_precision.py reference-dir run-dir... --csv out.csv --png out.png

Each directory holds critical-points.csv and wall_time. Critical points are
matched by branch, type and their order on the branch; a run whose list has
a different length is flagged. Prints a Markdown table.
"""
import argparse
import collections
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

plt = results.pyplot()
import matplotlib.ticker  # noqa: E402 (after the backend is chosen)

NAMED = [("P4 bif.", "spherical", "bifurcation", 0),
         ("P5 bif.", "spherical", "bifurcation", 1),
         ("P4 limit", "P4", "limit", 0),
         ("north limits", "dimple-north", "limit", None),
         ("both limits", "dimple-both", "limit", None)]


def critical(folder):
    groups = collections.defaultdict(list)
    for r in results.rows(os.path.join(folder, "critical-points.csv")):
        groups[(r["branch"], r["type"])].append(float(r["eps"]))
    return groups


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("reference")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", required=True)
    a = ap.parse_args()
    ref = critical(a.reference)
    rows = []
    for run in a.runs:
        c = critical(run)
        wall = float(open(os.path.join(run, "wall_time")).read())
        complete = sorted(c) == sorted(ref) and all(
            len(c[k]) == len(ref[k]) for k in ref)
        errors = [abs(x - y) for k in ref for x, y in zip(c.get(k, []), ref[k])]
        named = []
        for _, branch, typ, index in NAMED:
            pairs = list(zip(c.get((branch, typ), []), ref[(branch, typ)]))
            if index is not None:
                pairs = pairs[index:index + 1]
            named.append(max((abs(x - y) for x, y in pairs), default=float("nan")))
        rows.append(dict(run=os.path.basename(run).removeprefix("out-"),
                         wall_s=wall, max_err=max(errors),
                         n_critical=sum(len(v) for v in c.values()),
                         complete=complete, named=named))
    n_ref = sum(len(v) for v in ref.values())
    print(f"| run | wall s | critical points (reference {n_ref}) | max error | "
          + " | ".join(n for n, *_ in NAMED) + " |")
    print("|---" * (4 + len(NAMED)) + "|")
    for r in rows:
        flag = "" if r["complete"] else " (lists differ)"
        print(f"| {r['run']} | {r['wall_s']:.2f} | {r['n_critical']}{flag} | "
              f"{r['max_err']:.1e} | " + " | ".join(f"{e:.1e}" for e in r["named"]) + " |")
    with open(a.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "wall_s", "n_critical", "complete", "max_err"]
                   + [n.replace(" ", "_").replace(".", "") for n, *_ in NAMED])
        for r in rows:
            w.writerow([r["run"], f"{r['wall_s']:.3f}", r["n_critical"],
                        int(r["complete"]), f"{r['max_err']:.3e}"]
                       + [f"{e:.3e}" for e in r["named"]])
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for k, r in enumerate(rows):
        ax.loglog(r["wall_s"], r["max_err"], "o", color="C0")
        # Staggered labels: settings of equal error lie on one line.
        ax.annotate(r["run"], (r["wall_s"], r["max_err"]), fontsize=8,
                    xytext=(4, 4 + 10 * (k % 3)), textcoords="offset points")
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_formatter(matplotlib.ticker.ScalarFormatter())
    ax.axhline(1e-3, color="C3", ls="--", lw=1, label="target: 1e-3")
    ax.axvline(2.0, color="C2", ls="--", lw=1, label="target: 2 s")
    ax.set_xlabel("wall time of the study on one core (s, best of 3)")
    ax.set_ylabel("largest error of a critical eps")
    ax.set_title("Static Case I study: work against precision\n"
                 "(e: shell elements, s: largest step, t: location tolerance)")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    results.finish(fig, a.png)


if __name__ == "__main__":
    main()
