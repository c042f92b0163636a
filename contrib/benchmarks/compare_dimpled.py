#!/usr/bin/python3
"""Markdown table of dimpled-bubble runs against a reference run: max over
the run of the differences in V/V0, z_cm (um) and a2..a4 (the reference
interpolated linearly at each run's times), the final z_cm, steps and wall
time. Usage: compare_dimpled.py reference run... (folders out-NAME)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results


def load(name):
    data = results.timeseries(f"out-{name}")
    with open(f"out-{name}/wall_time") as f:
        return data, float(f.read())


reference, _ = load(sys.argv[1])
columns = ["V_over_V0", "z_cm_um", "a2", "a3", "a4"]
print("| run | steps | wall (s) | final z_cm (um) | "
      + " | ".join(f"max diff {c}" for c in columns) + " |")
print("|---" * (4 + len(columns)) + "|")
for name in sys.argv[1:]:
    data, wall = load(name)
    diffs = [np.max(np.abs(data[c] - np.interp(data["t"], reference["t"], reference[c])))
             for c in columns]
    print(f"| {name} | {len(data) - 1} | {wall:.0f} | {data['z_cm_um'][-1]:.5f} | "
          + " | ".join(f"{d:.2e}" for d in diffs) + " |")
