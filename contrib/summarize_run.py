#!/usr/bin/python3
"""Summary of a dynamic run's output directory as Markdown: the ranges of
V/V0 and a2..a6 and the smallest mesh quality over the whole run, then the
per-period table (mean speed, displacement, volume range) from periods.csv.

    contrib/summarize_run.py output-dynamics-case-I-1.7MHz [other-dir]

With a second directory (the same case on another mesh or step) the
per-period speeds of both are listed with their relative difference.
"""
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results


def ranges(directory):
    ts = results.timeseries(directory)
    out = ["| quantity | min | max |", "|---|---|---|"]
    for name in ["V_over_V0", "a2", "a3", "a4", "a5", "a6"]:
        out.append(f"| {name} | {ts[name].min():.4f} | {ts[name].max():.4f} |")
    if "min_det" in ts.dtype.names:
        out.append(f"| min det(dx/dX) | {ts['min_det'].min():.3f} | |")
    out.append(
        f"\n{len(ts) - 1} steps to t = {ts['t_us'][-1]:.4f} us, "
        f"Newton iterations per step {ts['newton_its'][1:].mean():.2f}"
    )
    return "\n".join(out)


def periods(directory):
    p = results.periods(directory)
    out = [
        "| period | u_mean (mm/s) | dz_cm (um) | V_min | V_max | a4_min |",
        "|---|---|---|---|---|---|",
    ]
    for row in p:
        out.append(
            f"| {int(row['period'])} | {1e3 * row['u_mean_m_per_s']:.3f} | "
            f"{row['dz_cm_um']:.5f} | {row['V_min']:.4f} | {row['V_max']:.4f} | "
            f"{row['a4_min']:.4f} |"
        )
    return "\n".join(out)


def compare(a, b):
    pa, pb = results.periods(a), results.periods(b)
    n = min(len(pa), len(pb))
    out = [
        f"| period | u_mean {a} (mm/s) | u_mean {b} (mm/s) | relative difference |",
        "|---|---|---|---|",
    ]
    for k in range(n):
        ua, ub = pa["u_mean_m_per_s"][k], pb["u_mean_m_per_s"][k]
        out.append(
            f"| {k + 1} | {1e3 * ua:.4f} | {1e3 * ub:.4f} | {abs(ua - ub) / abs(ub):.2%} |"
        )
    return "\n".join(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print(ranges(sys.argv[1]))
    print()
    print(periods(sys.argv[1]))
    if len(sys.argv) > 2:
        print()
        print(compare(sys.argv[1], sys.argv[2]))
