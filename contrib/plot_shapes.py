#!/usr/bin/python3
"""Shell meridians of a dynamic run at t = 0 and at the largest compression
and expansion among the written shapes, from DIR/shell-NNNNN.csv into
DIR/shapes.png (x mirrored, so the whole meridian section shows).

    contrib/plot_shapes.py output-dynamics-case-I-1.7MHz
"""
import glob
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

directory = sys.argv[1]
files = sorted(glob.glob(directory + "/shell-*.csv"))
if not files:
    sys.exit("no shell-*.csv in " + directory)


def volume(d):
    # V = pi int x^2 dz along the meridian (z decreasing from north to south)
    x, z = d["x_um"], d["z_um"]
    return -np.pi * np.trapz(x**2, z)


shapes = [np.genfromtxt(f, delimiter=",", names=True) for f in files]
volumes = np.array([volume(d) for d in shapes])
chosen = {"t = 0": 0, "largest compression": int(np.argmin(volumes)),
          "largest expansion": int(np.argmax(volumes))}
fig, ax = plt.subplots(figsize=(6, 6))
for label, k in chosen.items():
    d = shapes[k]
    line, = ax.plot(d["x_um"], d["z_um"],
                    label=f"{label} ({files[k].split('/')[-1]}, "
                          f"V/V0 = {volumes[k] / volumes[0]:.3f})")
    ax.plot(-d["x_um"], d["z_um"], color=line.get_color())
ax.set_aspect("equal")
ax.set_xlabel("x (um)")
ax.set_ylabel("z (um)")
ax.legend(fontsize="small")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(directory + "/shapes.png", dpi=120)
print("wrote", directory + "/shapes.png")
