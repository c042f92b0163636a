#!/usr/bin/python3
"""Plots of an mbshell-dynamics run: volume, centroid, shape modes and forces
against time, from DIR/timeseries.csv into DIR/timeseries.png."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results

plt = results.pyplot()
directory = sys.argv[1]
s = results.timeseries(directory)
fig, ax = plt.subplots(4, 1, figsize=(7, 10), sharex=True)
t = s['t_us']
ax[0].plot(t, s['V_over_V0'])
ax[0].set_ylabel('V / V0')
ax[1].plot(t, s['z_cm_um'])
ax[1].set_ylabel('centroid z_cm - z_cm(0) (um)')
for n in range(2, 7):
    ax[2].plot(t, s['a%d' % n], label='P%d' % n)
ax[2].set_ylabel('shape modes a_n / R0')
ax[2].legend(ncol=5, fontsize='small')
ax[3].plot(t, s['F_P'], label='F_P')
ax[3].plot(t, s['F_V'], label='F_V')
ax[3].set_ylabel('forces (dimensionless)')
ax[3].legend()
ax[3].set_xlabel('t (us)')
for a in ax:
    a.grid(alpha=0.3)
results.finish(fig, directory + '/timeseries.png')
