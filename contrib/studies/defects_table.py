#!/usr/bin/python3
"""The table of the defect study (studies/defects/README.md): for each case
and defect, the static branch's folds, the breathing resonances f_sf and
f_c, the swimming optimum and its settled speed, from the committed results
only. Writes STUDY/results/defects.csv, STUDY/results/rules.csv (the candidate
rules' predictions of the optimum against it), STUDY/results/settled-speeds.csv (every
run's settled speed, the figure's points) and STUDY/results/amplitude.csv
(the 0.5 MHz amplitude runs: whether and from which period the shell
buckles, largest |a_n| > BUCKLED, and V/V0 at maximum compression beside
the static V/V0 at the same eps), and draws
STUDY/results/speed-vs-frequency.png (the defects overlaid per case).

The settled speed of a run, its uncertainty and whether it has settled
are the settling rule of the programs (core/settling.h, doc/sweeps.md,
"Run until settled") with k = 5 two-period means: the last ten periods
counted back from the last (whole cycles of a period-doubled response),
their mean, half the range of the five two-period means, and settled when
that range is at most 2 % of the mean (or 1 mm/s) after at least ten
periods. Runs of fewer periods give the mean of the whole cycles they
have, and are not settled.
At each frequency the longest run counts (the settling runs over the
sweep's). The optimum is the ok run (not stopped by contact or a solver
failure) of the largest settled speed.

Usage: defects_table.py [ROOT]   (ROOT: the repository, default ../..)
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results  # noqa: E402
import mode_spectra  # noqa: E402

DEFECTS = ["literal", "cusp", "wide-deep"]
EPS_F = {"I": 0.8, "II": 0.6}
PAIRS = 5         # k: two-period means over the last 2k periods
TOLERANCE = 0.02  # relative, of their mean
FLOOR = 1e-3      # m/s: the absolute tolerance of slow runs
MINIMUM = 10      # periods
BUCKLED = 0.1     # largest |a_n|, as Sweep/Buckling threshold


def folders(root, case, defect):
    """(static, resonance stress-free, resonance compressed, [sweeps])."""
    mine = os.path.join(root, "studies", "defects", "results", f"case-{case}-{defect}")
    if defect == "literal":
        res = os.path.join(root, "studies", "resonance", "results")
        return (os.path.join(mine, "static"),
                os.path.join(res, f"case-{case}-stress-free"),
                os.path.join(res, f"case-{case}-compressed"),
                [os.path.join(root, "studies", f"frequency-sweep-case-{case}", "results"),
                 os.path.join(root, "studies", "settling", "results", f"case-{case}"),
                 os.path.join(mine, "peak")])
    return (os.path.join(mine, "static"), os.path.join(mine, "resonance-stress-free"),
            os.path.join(mine, "resonance-compressed"),
            [os.path.join(mine, "sweep"), os.path.join(mine, "settling"), os.path.join(mine, "peak")])


def two_period_means(run, periods=None):
    """(rows of the run's periods.csv, the rows of its settling window, the
    window's two-period mean speeds), over its first `periods` periods if
    given."""
    p = results.rows(os.path.join(run, "periods.csv"))[:periods]
    k = min(PAIRS, len(p) // 2)
    last = p[len(p) - 2 * k:]
    u = [float(r["u_mean_m_per_s"]) for r in last]
    return p, last, [0.5 * (u[i] + u[i + 1]) for i in range(0, len(u), 2)]


def settled_speed(run, periods=None):
    """(u, uncertainty, settled, periods, V_min, dominant modes) of a run
    folder from its periods.csv (its first `periods` periods if given), by
    the settling rule (above)."""
    p, last, pairs = two_period_means(run, periods)
    mean = sum(pairs) / len(pairs)
    uncertainty = 0.5 * (max(pairs) - min(pairs))
    settled = len(p) >= max(MINIMUM, 2 * PAIRS) and \
        max(pairs) - min(pairs) <= max(TOLERANCE * abs(mean), FLOOR)
    v_min = min(float(r["V_min"]) for r in last)
    amplitude = {m: max(max(abs(float(r[f"a{m}_min"])), abs(float(r[f"a{m}_max"]))) for r in last)
                 for m in range(2, 7)}
    modes = sorted(amplitude, key=amplitude.get, reverse=True)[:2]
    return mean, uncertainty, settled, len(p), v_min, modes


def runs(sweeps, case):
    """{f_MHz: (row of sweep.csv, run folder)}, the longest run at each f."""
    best = {}
    for d in sweeps:
        if not os.path.exists(os.path.join(d, "sweep.csv")):
            continue
        for r in results.sweep(d):
            if abs(float(r["eps"]) - EPS_F[case]) > 1e-12:
                continue
            f = float(r["f_MHz"])
            folder = results.run_folder(d, r)
            if f not in best or float(r["periods_run"]) >= float(best[f][0]["periods_run"]):
                best[f] = (r, folder)
    return best


def branch_volumes(static, eps):
    """V/V0 of the north-dimple branch where it crosses eps, in the order
    of the branch (two or three values between its folds)."""
    b = results.rows(os.path.join(static, "branch-dimple-north.csv"))
    found = []
    for p, q in zip(b, b[1:]):
        e0, e1 = float(p["eps"]), float(q["eps"])
        if (e0 - eps) * (e1 - eps) <= 0 and e0 != e1 and not (found and e0 == eps):
            w = (eps - e0) / (e1 - e0)
            found.append((1 - w) * float(p["V_over_V0"]) + w * float(q["V_over_V0"]))
    return found


def amplitude_runs(root, case, defect):
    """The amplitude study's rows: one per eps."""
    d = os.path.join(root, "studies", "defects", "results", f"case-{case}-{defect}", "amplitude")
    if not os.path.exists(d) and (case, defect) == ("I", "literal"):
        d = os.path.join(root, "studies", "amplitude-0.5MHz", "results")
    if not os.path.exists(os.path.join(d, "sweep.csv")) or \
            results.sweep(d)[0]["case"] != case:
        return []
    rows = []
    for r in results.sweep(d):
        folder = results.run_folder(d, r)
        p = results.rows(os.path.join(folder, "periods.csv"))
        largest = [max(max(abs(float(q[f"a{m}_min"])), abs(float(q[f"a{m}_max"]))) for m in range(2, 7))
                   for q in p]
        first = next((q["period"] for q, a in zip(p, largest) if a > BUCKLED), "")
        static = branch_volumes(os.path.join(root, "studies", "defects", "results",
                                             f"case-{case}-{defect}", "static"), float(r["eps"]))
        last = p[-4:]
        rows.append({"folder": folder, "case": case, "defect": defect, "f_MHz": r["f_MHz"], "eps": r["eps"],
                     "periods": len(p), "max_abs_a_n": f"{max(largest):.3g}",
                     "buckled": int(max(largest) > BUCKLED), "first_buckled_period": first,
                     "V_min_last4": f"{min(float(q['V_min']) for q in last):.4f}",
                     "V_static_at_eps": " / ".join(f"{v:.4f}" for v in static),
                     "u_last4_mm_per_s": f"{1e3 * sum(float(q['u_mean_m_per_s']) for q in last) / len(last):.4g}"})
    return rows


def spectrum(path):
    """A mode-spectra.csv as (f, {signal: amplitudes}, resolution): the
    resolution is that of the record, the padding times the bin."""
    import numpy as np
    t = results.columns(path)
    f = t["f_MHz"]
    return f, {n: t[n] for n in mode_spectra.SIGNALS}, mode_spectra.PADDING * (f[1] - f[0])


def shape_mode(path, n, share=0.05):
    """The compressed shape's mode n ringing after the step (MHz): the
    largest peak of a_n apart from the breathing line (the largest peak of
    V/V0, more than two resolutions away) if it has at least share of the
    largest a_n peak; else the breathing line itself (the mode rings with
    the volume, as at a smooth transition)."""
    f, a, resolution = spectrum(path)
    breathing = mode_spectra.peaks(f, a["V_over_V0"], count=1)[0][0]
    peaks = mode_spectra.peaks(f, a[f"a{n}"], count=8)
    top = max(h for _, h in peaks)
    apart = [(fp, h) for fp, h in peaks if abs(fp - breathing) > 2 * resolution and h >= share * top]
    return max(apart, key=lambda p: p[1])[0] if apart else breathing


def response(path, f_ext):
    """At the optimum: period-2 if the largest shape-mode line at f_ext/2
    is at least half the largest at f_ext (a period-doubled response),
    else period-1; its mode n (of the largest line at f_ext/2, or at f_ext)
    and the amplitudes of a_n at f_ext/2 and f_ext."""
    f, a, resolution = spectrum(path)

    def line(x, at):
        near = abs(f - at) <= 0.5 * resolution
        return float(x[near].max())
    half = {m: line(a[f"a{m}"], 0.5 * f_ext) for m in range(2, 7)}
    whole = {m: line(a[f"a{m}"], f_ext) for m in range(2, 7)}
    doubled = max(half.values()) >= 0.5 * max(whole.values())
    n = max(half, key=half.get) if doubled else max(whole, key=whole.get)
    return ("period-2" if doubled else "period-1"), n, half[n], whole[n]


def defect_of(static):
    """(theta0, w0, R0/R_sph) from the static run's parameters and log."""
    w0 = results.parameter(os.path.join(static, "parameters.prm"), "Imperfection/Amplitude w0")
    log = open(os.path.join(static, "static.log")).read()
    theta0 = log.split("theta0 = ")[1].split(",")[0]
    ratio = log.split("R0/R_sph = ")[1].split()[0]
    return float(theta0), float(w0), float(ratio)


def folds(static):
    """The north branch's limit points as 'eps/eps' (none: 'none')."""
    rows = [r for r in results.rows(os.path.join(static, "critical-points.csv"))
            if r["branch"] == "dimple-north" and r["type"] == "limit"]
    return " / ".join(f"{float(r['eps']):.4f}" for r in rows) if rows else "none"


def resonance(folder):
    """The step response's frequency (the fit of a damped sinusoid to R_eq,
    doc/resonance.md, or the FFT peak where the fit failed) and its damping
    ratio delta / sqrt(delta^2 + omega^2) (above 0.7: hardly an
    oscillation, an overdamped creep)."""
    r = results.rows(os.path.join(folder, "resonance.csv"))[-1]
    f = float(r["f_fit_MHz"]) if r["fit_converged"] == "1" else float(r["f_fft_MHz"])
    delta = float(r["damping_per_us"])
    return f, delta / math.hypot(delta, 2 * math.pi * f)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else \
        os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    out = os.path.join(root, "studies", "defects", "results")
    table, points, amplitudes = [], [], []
    for case in ["I", "II"]:
        for defect in DEFECTS:
            static, sf, c, sweeps = folders(root, case, defect)
            if not os.path.exists(os.path.join(static, "static.log")):
                continue
            theta0, w0, ratio = defect_of(static)
            amplitudes += amplitude_runs(root, case, defect)
            row = {"case": case, "defect": defect, "theta0": f"{theta0:.4g}", "w0": f"{w0:g}",
                   "R0_over_Rsph": f"{ratio:.6g}", "folds_eps": folds(static)}
            nothing = (float("nan"), float("nan"))
            f_sf = (resonance(sf) if os.path.exists(os.path.join(sf, "resonance.csv")) else nothing)[0]
            # The literal defect's compressed step: the 14-period run here
            # where it is made, else that of studies/resonance.
            longer = os.path.join(out, f"case-{case}-{defect}", "resonance-compressed")
            if os.path.exists(os.path.join(longer, "resonance.csv")):
                c = longer
            f_c, zeta_c = resonance(c) if os.path.exists(os.path.join(c, "resonance.csv")) else nothing
            row.update({"f_sf_MHz": f"{f_sf:.4g}", "f_c_MHz": f"{f_c:.4g}",
                        "f_c_damping_ratio": f"{zeta_c:.2g}",
                        "f_sf_minus_f_c_MHz": f"{f_sf - f_c:.4g}"})
            best = None
            for f, (r, folder) in sorted(runs(sweeps, case).items()):
                u, spread, settled, n, v_min, modes = settled_speed(folder)
                points.append({"case": case, "defect": defect, "f_MHz": f"{f:g}", "periods": n,
                               "u_settled_m_per_s": f"{u:.5g}", "u_uncertainty_m_per_s": f"{spread:.3g}",
                               "settled": int(settled), "status": r["status"],
                               "V_min": f"{v_min:.4g}", "modes": "/".join(map(str, modes))})
                if r["status"] == "ok" and (best is None or u > best[1]):
                    best = (f, u, spread, settled, n, v_min, modes)
            mine = os.path.join(out, f"case-{case}-{defect}")
            ringing = os.path.join(mine, "resonance-compressed", "mode-spectra.csv")
            if best:
                f, u, spread, settled, n, v_min, modes = best
                row.update({"f_opt_MHz": f"{f:g}", "f_opt_over_f_sf": f"{f / f_sf:.3g}",
                            "u_peak_m_per_s": f"{u:.4g}", "u_uncertainty_m_per_s": f"{spread:.2g}",
                            "periods": n, "settled": int(settled), "V_min_at_opt": f"{v_min:.3g}",
                            "dominant_modes": "/".join(map(str, modes))})
                at_opt = os.path.join(mine, f"mode-spectra-f{f:g}MHz.csv")
                if os.path.exists(at_opt):
                    kind, m, half, whole = response(at_opt, f)
                    row.update({"response": kind, "response_mode": m,
                                "a_n_at_half_f": f"{half:.3g}", "a_n_at_f": f"{whole:.3g}"})
                    if os.path.exists(ringing):
                        # The mode's resonance: the principal parametric one
                        # (f = 2 f_n) for a period-doubled response, the
                        # direct one (f = f_n) for a period-1 response.
                        f_n = shape_mode(ringing, m)
                        row.update({"f_n_c_MHz": f"{f_n:.3g}",
                                    "mode_resonance_MHz": f"{(2 if kind == 'period-2' else 1) * f_n:.3g}"})
                    free = os.path.join(mine, "resonance-stress-free", "mode-spectra.csv")
                    if os.path.exists(free):
                        row["f_n_sf_MHz"] = f"{shape_mode(free, m):.3g}"
            table.append(row)
    columns = ["case", "defect", "theta0", "w0", "R0_over_Rsph", "folds_eps", "f_sf_MHz", "f_c_MHz",
               "f_c_damping_ratio", "f_sf_minus_f_c_MHz", "f_opt_MHz", "f_opt_over_f_sf", "u_peak_m_per_s",
               "u_uncertainty_m_per_s", "periods", "settled", "V_min_at_opt", "dominant_modes",
               "response", "response_mode", "a_n_at_half_f", "a_n_at_f", "f_n_c_MHz",
               "mode_resonance_MHz", "f_n_sf_MHz"]
    results.write_rows(os.path.join(out, "defects.csv"), columns, table)
    results.write_rows(os.path.join(out, "settled-speeds.csv"), list(points[0].keys()), points)
    write_rules(table, os.path.join(out, "rules.csv"))
    if amplitudes:
        results.write_rows(os.path.join(out, "amplitude.csv"), list(amplitudes[0].keys())[1:],
                           amplitudes)
    figure(points, os.path.join(out, "speed-vs-frequency.png"))
    spectra_figure(table, out, os.path.join(out, "mode-spectra.png"))
    shapes_figure(amplitudes, out, os.path.join(out, "amplitude-shapes.png"))


def write_rules(table, path):
    """Each candidate rule's prediction of f_opt and its error (MHz): the
    reference study's f_sf - f_c; a fixed fraction of f_sf (the mean of
    f_opt/f_sf over the rows: one number for all); twice the compressed
    shape's ringing of the subharmonic mode (the principal parametric
    resonance f = 2 f_n)."""
    rows = [r for r in table if r.get("f_opt_MHz")]
    k = sum(float(r["f_opt_over_f_sf"]) for r in rows) / len(rows)
    out = []
    for r in rows:
        f_opt, f_sf = float(r["f_opt_MHz"]), float(r["f_sf_MHz"])
        rules = {"f_sf_minus_f_c": float(r["f_sf_minus_f_c_MHz"]),
                 "fraction_of_f_sf": k * f_sf,
                 "mode_resonance": float(r.get("mode_resonance_MHz") or "nan")}
        q = {"case": r["case"], "defect": r["defect"], "f_opt_MHz": r["f_opt_MHz"],
             "fraction": f"{k:.3f}"}
        for name, f in rules.items():
            q[name + "_MHz"] = f"{f:.3g}"
            q[name + "_error_MHz"] = f"{f - f_opt:+.2f}" if f == f else ""
        out.append(q)
    results.write_rows(path, list(out[0].keys()), out)


def figure(points, path):
    plt = results.pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, case in zip(axes, ["I", "II"]):
        for defect, marker in zip(DEFECTS, "osd"):
            p = [q for q in points if q["case"] == case and q["defect"] == defect]
            if not p:
                continue
            f = [float(q["f_MHz"]) for q in p]
            u = [float(q["u_settled_m_per_s"]) for q in p]
            e = [float(q["u_uncertainty_m_per_s"]) for q in p]
            line = ax.errorbar(f, u, yerr=e, marker=marker, capsize=2, label=defect)
            for q, x, y in zip(p, f, u):
                if not q["settled"] or q["status"] != "ok":
                    ax.plot(x, y, marker, mfc="white", mec=line[0].get_color(), zorder=5)
        ax.set_xlabel("drive frequency (MHz)")
        ax.set_ylabel("settled speed toward the dimple (m/s)")
        ax.set_title(f"Case {case}, eps = {EPS_F[case]} (open: not settled or stopped)")
        ax.grid(alpha=0.3)
        ax.legend()
    results.finish(fig, path)


def spectra_figure(table, out, path):
    """Per case and defect with a spectrum at the optimum: left, the
    spectra of V/V0 and a2..a6 over the optimum's last ten periods against
    f/f_opt; right, the shape modes ringing after the compressed step, with
    f_c and f_opt/2 marked."""
    rows = [r for r in table if r.get("f_opt_MHz") and os.path.exists(
        os.path.join(out, f"case-{r['case']}-{r['defect']}", f"mode-spectra-f{r['f_opt_MHz']}MHz.csv"))]
    if not rows:
        return
    plt = results.pyplot()
    fig, axes = plt.subplots(len(rows), 2, figsize=(11, 2.6 * len(rows)), squeeze=False)
    for (left, right), r in zip(axes, rows):
        mine = os.path.join(out, f"case-{r['case']}-{r['defect']}")
        f_opt, f_sf, f_c = float(r["f_opt_MHz"]), float(r["f_sf_MHz"]), float(r["f_c_MHz"])
        f, a, _ = spectrum(os.path.join(mine, f"mode-spectra-f{r['f_opt_MHz']}MHz.csv"))
        for name in mode_spectra.SIGNALS:
            left.semilogy(f / f_opt, a[name], lw=0.9, label=name.replace("_over_", "/"))
        for x, style, label in ((f_sf / f_opt, "k--", "f_sf"), (f_c / f_opt, "k:", "f_c")):
            left.axvline(x, color="k", ls=style[1:], lw=0.8, label=label)
        left.set_xlim(0, 3)
        left.set_ylim(1e-4, 1)
        left.set_xlabel("f / f_opt")
        left.set_title(f"Case {r['case']}, {r['defect']}: at f_opt = {f_opt:g} MHz", fontsize=9)
        left.legend(fontsize=6, ncol=2)
        ringing = os.path.join(mine, "resonance-compressed", "mode-spectra.csv")
        if os.path.exists(ringing):
            f, a, _ = spectrum(ringing)
            for name in mode_spectra.SIGNALS:
                right.semilogy(f, a[name], lw=0.9, label=name.replace("_over_", "/"))
            right.axvline(f_c, color="k", ls=":", lw=0.8, label="f_c")
            right.axvline(0.5 * f_opt, color="r", ls="--", lw=0.8, label="f_opt / 2")
            right.set_xlim(0, 4)
            right.set_xlabel("f (MHz)")
            right.set_title("compressed step: the shape ringing", fontsize=9)
            right.legend(fontsize=6, ncol=2)
    results.finish(fig, path)


def static_shapes(static, eps):
    """The static shells where the north-dimple branch crosses eps, as
    (V/V0, x, z) arrays: the shapes of Study/Shape eps values, each found
    by its arclength (shapes-dimple-north.pvd) on the branch."""
    import re
    import numpy as np
    pvd = open(os.path.join(static, "shapes-dimple-north.pvd")).read()
    b = results.columns(os.path.join(static, "branch-dimple-north.csv"))
    found = []
    for s, name in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)\.vtu"', pvd):
        e = np.interp(float(s), b["arclength"], b["eps"])
        if abs(e - eps) < 5e-3:  # the arclength interpolated on the table
            v = np.interp(float(s), b["arclength"], b["V_over_V0"])
            c = results.columns(os.path.join(static, name + ".csv"))
            found.append((v, c["x_um"], c["z_um"]))
    return found


def shapes_figure(amplitudes, out, path):
    """The 0.5 MHz amplitude runs: the shell at the last period's maximum
    compression (solid) beside the static shells at the same eps (dashed),
    each about its poles' midpoint; a row per case and defect."""
    import numpy as np
    runs = [a for a in amplitudes
            if os.path.exists(os.path.join(a["folder"], "compression-last-period.csv"))]
    keys = sorted({(a["case"], a["defect"]) for a in runs}, key=lambda k: (k[0], DEFECTS.index(k[1])))
    if not keys:
        return
    eps = {k: [a for a in runs if (a["case"], a["defect"]) == k] for k in keys}
    columns = max(len(v) for v in eps.values())
    plt = results.pyplot()
    fig, axes = plt.subplots(len(keys), columns, figsize=(3.2 * columns, 3.3 * len(keys)), squeeze=False)

    def draw(ax, x, z, style, label):
        z = z - 0.5 * (z[0] + z[-1])
        ax.plot(x, z, style, lw=1, label=label)
        ax.plot(-x, z, style, lw=1)
    for row, k in zip(axes, keys):
        for ax, a in zip(row, eps[k]):
            c = results.columns(os.path.join(a["folder"], "compression-last-period.csv"))
            draw(ax, c["x_um"], c["z_um"], "r-", f"period {a['periods']}, V/V0 = {a['V_min_last4']}")
            static = os.path.join(out, f"case-{k[0]}-{k[1]}", "static")
            for v, x, z in static_shapes(static, float(a["eps"])):
                draw(ax, x, z, "k--", f"static, V/V0 = {v:.3f}")
            ax.set_aspect("equal")
            ax.set_title(f"Case {k[0]}, {k[1]}, eps = {a['eps']}", fontsize=8)
            ax.legend(fontsize=5, loc="lower center")
            ax.tick_params(labelsize=6)
        for ax in row[len(eps[k]):]:
            ax.axis("off")
    results.finish(fig, path)


if __name__ == "__main__":
    main()
