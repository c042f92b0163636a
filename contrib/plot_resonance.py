#!/usr/bin/python3
"""Step response and spectrum of a resonance run (mbshell-dynamics with
Resonance/Analyse step response = true).

Usage: plot_resonance.py run-dir [out.png]   (default run-dir/resonance.png)

Left: R_eq(t) with the fitted damped oscillation; right: the amplitude
spectrum (Hann window, zero padded) with the FFT peak and the fitted
frequency marked.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results

plt = results.pyplot()


def main():
    run = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(run, "resonance.png")
    series = results.rows(os.path.join(run, "timeseries.csv"))
    res = results.rows(os.path.join(run, "resonance.csv"))[0]
    spectrum = results.rows(os.path.join(run, "spectrum.csv"))
    t = [float(r["t_us"]) for r in series]
    R = [float(r["R_eq_um"]) for r in series]
    # R0 from R_eq = R0 (V/V0)^(1/3): the fit is in units of R0.
    R0 = R[0] / float(series[0]["V_over_V0"]) ** (1. / 3.)
    t0 = float(res["t0_us"])
    f, d = float(res["f_fit_MHz"]), float(res["damping_per_us"])
    A, phi = float(res["amplitude_R_over_R0"]), float(res["phase"])
    c = float(res["offset_R_over_R0"])
    t_fit = [x for x in t if x >= t0]
    R_fit = [R0 * (c + A * math.exp(-d * (x - t0)) *
                   math.cos(2 * math.pi * f * (x - t0) + phi)) for x in t_fit]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    ax1.plot(t, R, color="C0", lw=1.2, label="R_eq (mbshell)")
    ax1.plot(t_fit, R_fit, color="C3", lw=0.8, ls="--",
             label=f"fit: {f:.3f} MHz, damping {d:.3f}/us")
    ax1.set_xlabel("t (us)")
    ax1.set_ylabel("R_eq (um)")
    ax1.set_title(f"Case {res['case']}: step eps {float(res['start_eps']):g} -> "
                  f"{float(res['step_eps']):g}")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    fs = [float(r["f_MHz"]) for r in spectrum]
    amp = [float(r["amplitude"]) for r in spectrum]
    ax2.plot(fs, amp, color="C0", lw=1.2)
    ax2.axvline(float(res["f_fft_MHz"]), color="C2", ls=":",
                label=f"FFT peak {float(res['f_fft_MHz']):.3f} MHz")
    ax2.axvline(f, color="C3", ls="--", label=f"fit {f:.3f} MHz")
    ax2.set_xlabel("f (MHz)")
    ax2.set_ylabel("amplitude of R_eq / R0")
    ax2.set_title(f"record {float(res['record_us']):.2f} us (1/T = "
                  f"{float(res['resolution_MHz']):.3f} MHz), bin "
                  f"{float(res['bin_MHz']):.4f} MHz, Hann")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    results.finish(fig, png, dpi=110)


if __name__ == "__main__":
    main()
