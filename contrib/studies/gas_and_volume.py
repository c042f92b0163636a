#!/usr/bin/python3
"""The gas invariant P_G V^gamma (exact for the polytropic gas) and the
drift of the per-period mean volume of a dynamic run.

    gas_and_volume.py RUN-DIR GAMMA
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

d = sys.argv[1]; gamma = float(sys.argv[2])
r = results.rows(d + "/timeseries.csv")
t = np.array([float(x["t"]) for x in r]); V = np.array([float(x["V_over_V0"]) for x in r])
P = np.array([float(x["P_G_Pa"]) for x in r])
inv = P * V**gamma
print("gas invariant P_G V^gamma: max relative deviation %.2e over %d states" % (np.abs(inv / inv[0] - 1).max(), len(r)))
T = 2 * math.pi; n = int(round(t[-1] / T))
means = []
for k in range(n):
    m = (t >= k * T - 1e-9) & (t <= (k + 1) * T + 1e-9)
    tt, vv = t[m], V[m]
    means.append(np.trapz(vv, tt) / (tt[-1] - tt[0]))
means = np.array(means)
print("periods %d; mean V/V0: period 1 %.8f, period %d %.8f, last %.8f" % (n, means[0], n // 2, means[n // 2 - 1], means[-1]))
half = means[n // 2:]
slope = np.polyfit(np.arange(len(half)), half, 1)[0]
print("drift of the per-period mean V/V0 over the second half: %.2e per period (spread %.2e)" % (slope, half.std()))
