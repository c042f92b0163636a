#!/usr/bin/python3
"""Errors of dynamic runs against a reference run, for work-precision
studies. Usage:

    work_precision.py [--first N] [--late A B] reference run...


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
  * z_err_um: |z_cm - z_cm_ref| at the last time both runs reach.
With --first N, u_err_rel and u_err_worst_period are taken over periods
1..N only. With --late A B, also
  * u_late, u_late_ref: the mean of the per-period speeds over periods
    A..B (the mean of the two-period means: a period-doubled response is
    averaged over whole cycles) of the run and of the reference;
  * u_late_err: |u_late - u_late_ref| / |u_late_ref|;
  * u_late_spread: the largest deviation of a two-period mean over A..B
    from u_late, relative to u_late (how settled the run is).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results


def load(folder):
    """timeseries.csv (None if the folder keeps only periods.csv, as the
    committed results do), periods.csv and the wall time."""
    try:
        ts = results.timeseries(folder)
    except OSError:
        ts = None
    periods = results.periods(folder)
    try:
        with open(f"{folder}/wall_time") as f:
            wall = float(f.read())
    except OSError:
        try:  # a sweep's run folder keeps it in sweep.csv
            wall = float(results.sweep(folder)[0]["wall_s"])
        except (OSError, ValueError, IndexError, KeyError):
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


def late_mean(periods, a, b):
    """Mean speed over periods a..b and the largest relative deviation of
    its two-period means (nan if the run is shorter)."""
    u = periods["u_mean_m_per_s"]
    if len(u) < b:
        return float("nan"), float("nan")
    window = u[a - 1:b]
    mean = np.mean(window)
    pairs = window[: len(window) // 2 * 2].reshape(-1, 2).mean(axis=1)
    return mean, np.max(np.abs(pairs - mean)) / abs(mean)


def series_errors(ts_r, ts):
    """max |V/V0 - ref| over the common times and |z_cm - ref| at the last
    one (nan without both time series)."""
    if ts is None or ts_r is None:
        return float("nan"), float("nan")
    t_common = ts["t"] <= ts_r["t"][-1] + 1e-12
    V = cubic_at(ts["t"][t_common], ts_r["t"], ts_r["V_over_V0"])
    V_err = np.max(np.abs(ts["V_over_V0"][t_common] - V))
    last = np.nonzero(t_common)[0][-1]
    z_ref = cubic_at(ts["t"][last:last + 1], ts_r["t"], ts_r["z_cm_um"])[0]
    return V_err, abs(ts["z_cm_um"][last] - z_ref)


def errors(ref, run, first=None, late=None):
    ts_r, p_r, _ = ref
    ts, p, wall = run
    V_err, z_err = series_errors(ts_r, ts)
    n = min(len(p), len(p_r))
    if first:
        n = min(n, first)
    u, u_r = p["u_mean_m_per_s"][:n], p_r["u_mean_m_per_s"][:n]
    diff = np.abs(u - u_r)
    u_err = np.max(diff) / np.max(np.abs(u_r))
    worst = np.max(diff / np.maximum(np.abs(u_r), 1e-300))
    steps = len(ts) - 1 if ts is not None else float("nan")
    newton = int(np.sum(ts["newton_its"])) if ts is not None else float("nan")
    e = dict(steps=steps, newton=newton,
             wall_s=wall, V_err=V_err, u_err_rel=u_err,
             u_err_worst_period=worst, z_err_um=z_err, periods=n)
    if late:
        e["u_late"], e["u_late_spread"] = late_mean(p, *late)
        e["u_late_ref"], _ = late_mean(p_r, *late)
        e["u_late_err"] = abs(e["u_late"] - e["u_late_ref"]) / abs(
            e["u_late_ref"])
    return e


def main():
    args = sys.argv[1:]
    first, late = None, None
    while args and args[0].startswith("--"):
        if args[0] == "--first":
            first, args = int(args[1]), args[2:]
        elif args[0] == "--late":
            late, args = (int(args[1]), int(args[2])), args[3:]
        else:
            sys.exit(__doc__)
    if len(args) < 2:
        sys.exit(__doc__)
    ref = load(args[0])
    keys = ["steps", "newton", "wall_s", "V_err", "u_err_rel",
            "u_err_worst_period", "z_err_um", "periods"]
    if late:
        keys += ["u_late", "u_late_ref", "u_late_err", "u_late_spread"]
    print("run," + ",".join(keys))
    for folder in args[1:]:
        e = errors(ref, load(folder), first, late)
        print(folder.rstrip("/").split("/")[-1] + ","
              + ",".join(f"{e[k]:.4g}" for k in keys))


if __name__ == "__main__":
    main()
