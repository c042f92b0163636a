#!/usr/bin/python3
"""Errors of dynamic runs against a reference run, for work-precision
studies. Usage:

    work_precision.py reference run...      (run folders)

Each folder holds the outputs of mbshell-dynamics (timeseries.csv,
periods.csv) and a file wall_time (seconds). Printed per run, as CSV:
  * V_err: max over the run of |V/V0 - V/V0_ref|, the reference
    interpolated (cubic) at the run's times;
  * u_err_rel: max over the periods of |u_k - u_ref,k| (the per-period
    mean speeds of periods.csv) relative to max_k |u_ref,k|, the peak
    period speed (a relative error per period is meaningless where the
    mean speed passes through zero);
  * u_err_worst_period: the same difference relative to |u_ref,k| of its
    own period, worst period (for the record);
  * z_err_um: |z_cm(end) - z_cm_ref(end)|.
"""
import sys
import numpy as np


def load(folder):
    ts = np.genfromtxt(f"{folder}/timeseries.csv", delimiter=",", names=True)
    periods = np.genfromtxt(f"{folder}/periods.csv", delimiter=",", names=True)
    periods = np.atleast_1d(periods)
    try:
        with open(f"{folder}/wall_time") as f:
            wall = float(f.read())
    except OSError:
        wall = float("nan")
    return ts, periods, wall


def cubic_at(t, tr, yr):
    """Piecewise cubic Lagrange interpolation of (tr, yr) at t."""
    idx = np.clip(np.searchsorted(tr, t) - 2, 0, len(tr) - 4)
    out = np.zeros_like(t)
    for k in range(4):
        lk = np.ones_like(t)
        for m in range(4):
            if m != k:
                lk *= (t - tr[idx + m]) / (tr[idx + k] - tr[idx + m])
        out += lk * yr[idx + k]
    return out


def errors(ref, run):
    ts_r, p_r, _ = ref
    ts, p, wall = run
    V = cubic_at(ts["t"], ts_r["t"], ts_r["V_over_V0"])
    V_err = np.max(np.abs(ts["V_over_V0"] - V))
    n = min(len(p), len(p_r))
    u, u_r = p["u_mean_m_per_s"][:n], p_r["u_mean_m_per_s"][:n]
    diff = np.abs(u - u_r)
    u_err = np.max(diff) / np.max(np.abs(u_r))
    worst = np.max(diff / np.maximum(np.abs(u_r), 1e-300))
    z_err = abs(ts["z_cm_um"][-1] - ts_r["z_cm_um"][-1])
    return dict(steps=len(ts) - 1, newton=int(np.sum(ts["newton_its"])),
                wall_s=wall, V_err=V_err, u_err_rel=u_err,
                u_err_worst_period=worst, z_err_um=z_err, periods=n)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    ref = load(sys.argv[1])
    keys = ["steps", "newton", "wall_s", "V_err", "u_err_rel",
            "u_err_worst_period", "z_err_um", "periods"]
    print("run," + ",".join(keys))
    for folder in sys.argv[2:]:
        e = errors(ref, load(folder))
        print(folder.rstrip("/").split("/")[-1] + ","
              + ",".join(f"{e[k]:.4g}" for k in keys))


if __name__ == "__main__":
    main()
