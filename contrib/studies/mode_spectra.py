#!/usr/bin/python3
"""The spectra of a run's breathing and shape modes: the amplitude spectra
of V/V0 and of the Legendre coefficients a2..a6 of timeseries.csv over the
run from a given time on (the settled periods of a forced run, or the
ringing of a step response after its start), each with its mean removed,
a Hann window and eight-fold zero padding (doc/sweeps.md, "Spectra").

Writes OUT.csv, one row per frequency up to FMAX MHz (f_MHz, f_over_fref,
V, a2..a6: one-sided amplitudes) and prints, for each signal, its three
largest peaks (frequency by a parabola through the three top bins).
The frequency resolution is 1/(record length): ten periods of the drive
resolve f_ext/10; a peak's frequency is good to a fraction of that.

Usage: mode_spectra.py RUN FREF_MHZ FROM_US FMAX_MHZ OUT.csv
  FREF_MHZ: the drive's frequency (the f_over_fref column), FROM_US: the
  start of the record (μs).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results  # noqa: E402

SIGNALS = ["V_over_V0", "a2", "a3", "a4", "a5", "a6"]
PADDING = 8


def spectra(ts, t_from_us):
    """Uniform resampling of the record from t_from_us on (the steps are
    fixed after the start-up, so this only fills the start-up's halvings),
    then the windowed, padded amplitude spectra: (f_MHz, {signal: |X|})."""
    import numpy as np
    keep = ts["t_us"] >= t_from_us
    t = ts["t_us"][keep]
    if len(t) < 16:
        raise SystemExit(f"only {len(t)} samples after {t_from_us} us")
    dt = np.median(np.diff(t))
    grid = np.arange(t[0], t[-1] + 0.5 * dt, dt)
    window = np.hanning(len(grid))
    n = PADDING * len(grid)
    f = np.fft.rfftfreq(n, dt)
    out = {}
    for s in SIGNALS:
        x = np.interp(grid, t, ts[s][keep])
        x = (x - x.mean()) * window
        # one-sided amplitude of a sinusoid, corrected for the window's gain
        out[s] = 2. * np.abs(np.fft.rfft(x, n)) / window.sum()
    return f, out


def peaks(f, a, count=3):
    """The count largest local maxima of a, each refined by a parabola
    through its bin and the two beside it: [(f, amplitude)]."""
    import numpy as np
    i = np.where((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:]))[0] + 1
    i = i[np.argsort(a[i])[::-1][:count]]
    found = []
    for k in i:
        y0, y1, y2 = a[k - 1], a[k], a[k + 1]
        d = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2) if y0 - 2 * y1 + y2 != 0 else 0.
        found.append((f[k] + d * (f[1] - f[0]), y1 - 0.25 * (y0 - y2) * d))
    return found


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    run, fref, t_from, fmax, out = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), \
        float(sys.argv[4]), sys.argv[5]
    f, a = spectra(results.timeseries(run), t_from)
    keep = f <= fmax
    with open(out, "w") as o:
        o.write("f_MHz,f_over_fref," + ",".join(SIGNALS) + "\n")
        for k in range(keep.sum()):
            o.write(f"{f[k]:.6g},{f[k] / fref:.6g}," + ",".join(f"{a[s][k]:.6g}" for s in SIGNALS) + "\n")
    for s in SIGNALS:
        listed = ", ".join(f"{p:.3f} MHz ({p / fref:.2f} f) {h:.3g}" for p, h in peaks(f[keep], a[s][keep]))
        print(f"{s}: {listed}")


if __name__ == "__main__":
    main()
