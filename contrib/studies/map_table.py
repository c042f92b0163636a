#!/usr/bin/python3
"""The operating map (doc/operating-map.md): every run of the map sweeps of
STUDY/results/*/sweep.csv as a row of STUDY/results/map.csv, with the
status of the boundary it reached, and a contour figure per case of the
settled speed over frequency and amplitude with that boundary drawn and
the fastest ok point marked (STUDY/results/map-case-C.png).

The status of a run:
* contact, mesh, solver failure: the run's own (sweep.csv): the shell
  touched itself, the liquid's mesh could not follow it, another failure;
* collapse: an ok run whose volume reached INERTIAL_VOLUME (8 V0, R_max =
  2 R0), the classical threshold beyond which the bubble's collapse is
  inertial (Flynn 1975; Apfel & Holland 1991, Ultrasound Med. Biol.
  17:179);
* ok otherwise.
Beside the status, `ruptured` says whether the shell stretched its area
locally by more than RUPTURE_AREA_STRAIN (5 %): lipid bilayers rupture at
3-5 % areal strain (Morris & Homann 2001, J. Membr. Biol. 179:79), and a
lipid monolayer's elastic regime ends where its tension chi (A/A0 - 1)
reaches the break-up tension, at least that of clean water (Marmottant et
al. 2005, J. Acoust. Soc. Am. 118:3499): 0.072/chi, 3.6 % for chi = 2
N/m. The shell law of the model stays elastic beyond it; a run marked
ruptured is one whose shell a real lipid coat would not have kept.
The settled speed and its uncertainty are the runs' own (Forcing/Settling).
`u_drift_m_per_s` is the change of the two-period means across the
settling window by a least-squares line (its slope times the window less
one two-period mean; blank where the run folder has no periods.csv): the
uncertainty, half the spread of the means, does not say whether they
still move one way; a drift as large as the spread says they do.
The column `sweep` names the results folder a row comes from. A run of
an extension (results/extend-C-*: the map's runs again with a larger
maximum of periods) replaces the map's run at its point in fastest.csv,
drives.csv and the figure; map.csv has both.

The map's runs of the literal defect at the amplitude and shell of the
dense sweeps (studies/defects: Case I at eps = 0.8, Case II at 0.6) and at
one of their frequencies are written beside the dense sweeps' runs to
STUDY/results/map-vs-dense.csv, with whether the two settled speeds agree
within the sum of their settling uncertainties (where both ran to their
end), whether they stopped at the same boundary, and the settling rule
over the longer run's first periods, as many as the shorter one ran (the
two are the same run up to there), and whether they agree within the
sum of their uncertainties and the magnitudes of their drifts (where both
run folders have their periods.csv). STUDY/results/fastest.csv
has, per map sweep and amplitude, the fastest ok run and the count of runs of
each status; STUDY/results/drives.csv per map sweep the fastest ok run and
the fastest ok run whose four grid neighbours are ok (the drive of a shell
grid); STUDY/results/design.csv the runs of the shell grids
(results/design-*), by chi and k_b.

Usage: map_table.py STUDY [ROOT]   (the study's folder; ROOT the
       repository, default the one of this script)
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results  # noqa: E402
from defects_table import EPS_F, folders, runs, settled_speed, two_period_means  # noqa: E402
from search_table import beside_dense, dense  # noqa: E402

RUPTURE_AREA_STRAIN = 0.05
INERTIAL_VOLUME = 8.0
COLUMNS = ["case", "f_MHz", "eps", "chi_N_per_m", "kb_N_m", "periods_run",
           "u_settled_m_per_s", "u_uncertainty_m_per_s", "settled", "status",
           "ruptured", "V_min", "V_max", "min_area_stretch", "max_area_stretch",
           "run_status", "diagnosis", "sweep", "u_drift_m_per_s"]


def has_periods(run):
    """Whether the run folder (None: no folder) has its periods.csv."""
    return run is not None and os.path.exists(os.path.join(run, "periods.csv"))


def drift(run):
    """The change of the run's two-period means across its settling window
    by a least-squares line, m/s ('' without periods.csv or with fewer than
    two means)."""
    if not has_periods(run):
        return ""
    pairs = two_period_means(run)[2]
    n = len(pairs)
    if n < 2:
        return ""
    x0, y0 = (n - 1) / 2, sum(pairs) / n
    slope = sum((i - x0) * (y - y0) for i, y in enumerate(pairs)) / \
        sum((i - x0) ** 2 for i in range(n))
    return f"{slope * (n - 1):.4g}"


def imperfection(prm):
    """The entries of the subsection Imperfection of a prm file, a dict."""
    return {key[len("Imperfection/"):]: value for key, value in results.parameters(prm).items()
            if key.startswith("Imperfection/")}


def same_defect(run, reference):
    """Whether a run's Imperfection entries have the values of every entry
    the reference prm file sets."""
    return all(run.get(key) == value for key, value in reference.items())


def write_against_dense(root, rows, path):
    """The rows of the map sweeps and their extensions (not the shell
    grids, whose reference shell repeats a map run) at the dense sweeps'
    amplitude, shell and defect (the Imperfection and Case entries of
    prm/sweep-case-C-frequency.prm), at a frequency they ran, beside their
    runs (map-vs-dense.csv)."""
    out = []
    for case in sorted({r["case"] for r in rows}):
        reference = os.path.join(root, "prm", f"sweep-case-{case}-frequency.prm")
        if case not in EPS_F or not os.path.exists(reference):
            continue
        shell = (float(results.parameter(reference, "Case/Area dilatation modulus chi (N/m)")),
                 float(results.parameter(reference, "Case/Bending modulus kb (N m)")))
        literal = imperfection(reference)
        by_f = {float(g["f_MHz"]): g for g in dense(root, case, "literal")}
        dense_runs = runs(folders(root, case, "literal")[3], case)
        for r in rows:
            f = float(r["f_MHz"])
            if r["case"] != case or r["sweep"].startswith("design-") or \
                    not same_defect(r["imperfection"], literal) or f not in by_f or \
                    abs(float(r["eps"]) - EPS_F[case]) > 1e-12 or \
                    (float(r["chi_N_per_m"]), float(r["kb_N_m"])) != shell:
                continue
            g = by_f[f]
            row = beside_dense(
                {"sweep": r["sweep"], "case": case, "f_MHz": r["f_MHz"], "eps": r["eps"],
                 "status": r["status"],
                 "periods_run": r["periods_run"]}, "map", abs(float(r["u_settled_m_per_s"])),
                float(r["u_uncertainty_m_per_s"]), g)
            # Speeds are compared where both runs ran to their end; a run
            # stopped at a boundary agrees by reaching the same one.
            row["same_status"] = int(r["status"] == g["status"])
            if r["status"] != "ok" or g["status"] != "ok":
                row["within_uncertainties"] = ""
            # The same rule over the longer run's first periods, as many as
            # the shorter one ran: the two are the same run up to there.
            n, m = int(g["periods"]), int(r["periods_run"])
            run = results.run_folder(r["folder"], r)
            if m >= n and has_periods(run):
                row["map_u_over_dense_periods_m_per_s"] = f"{abs(settled_speed(run, n)[0]):.5g}"
            dense_run = dense_runs[f][1] if f in dense_runs else None
            if n > m and has_periods(dense_run):
                row["dense_u_over_map_periods_m_per_s"] = f"{abs(settled_speed(dense_run, m)[0]):.5g}"
            # With each run's drift across its window added to its
            # uncertainty: a bound on what a later window may give.
            drifts = (r["u_drift_m_per_s"], drift(dense_run))
            if row["within_uncertainties"] != "" and "" not in drifts:
                bound = float(r["u_uncertainty_m_per_s"]) + float(g["u_uncertainty_m_per_s"]) + \
                    sum(abs(float(d)) for d in drifts)
                difference = abs(float(r["u_settled_m_per_s"])) - abs(float(g["u_settled_m_per_s"]))
                row["within_uncertainties_and_drifts"] = int(abs(difference) <= bound + 1e-12)
            out.append(row)
    results.write_rows(path, ["sweep", "case", "f_MHz", "eps", "map_status", "map_periods",
                              "map_u_m_per_s", "map_uncertainty_m_per_s", "dense_status",
                              "dense_periods", "dense_u_m_per_s", "dense_uncertainty_m_per_s",
                              "within_uncertainties", "within_uncertainties_and_drifts", "same_status",
                              "map_u_over_dense_periods_m_per_s",
                              "dense_u_over_map_periods_m_per_s"], out)


def map_points(rows):
    """The rows of the map sweeps (results/case-C), each replaced by the
    row of an extension (results/extend-C-*) at the same frequency and
    amplitude where there is one: the same run, continued beyond the
    map's maximum periods, whose status and speed are the later ones."""
    later = {(r["case"], r["f_MHz"], r["eps"]): r for r in rows
             if r["sweep"].startswith(f"extend-{r['case']}-")}
    return [later.get((r["case"], r["f_MHz"], r["eps"]), r) for r in rows
            if r["sweep"] == f"case-{r['case']}"]


def write_fastest(rows, path):
    """Per map (rows: map_points, the map sweeps with their extensions)
    and amplitude: the fastest ok run, and the runs of each other status
    (fastest.csv). The shell grids have design.csv."""
    out = []
    for case in sorted({r["case"] for r in rows}):
        for eps in sorted({float(r["eps"]) for r in rows if r["case"] == case}):
            at = [r for r in rows if r["case"] == case and float(r["eps"]) == eps]
            sweep = f"case-{case}"
            ok = [r for r in at if r["status"] == "ok"]
            q = {"sweep": sweep, "case": at[0]["case"], "eps": at[0]["eps"], "runs": len(at),
                 "ok": len(ok), "contact": sum(r["status"] == "contact" for r in at),
                 "mesh": sum(r["status"] == "mesh" for r in at),
                 "collapse": sum(r["status"] == "collapse" for r in at),
                 "solver_failure": sum(r["status"] == "solver failure" for r in at)}
            if ok:
                best = results.fastest(ok)
                q.update({"f_fastest_MHz": best["f_MHz"],
                          "u_fastest_m_per_s": f"{abs(float(best['u_settled_m_per_s'])):.4g}",
                          "u_uncertainty_m_per_s": f"{float(best['u_uncertainty_m_per_s']):.2g}",
                          "settled": best["settled"], "V_max": f"{float(best['V_max']):.3g}",
                          "max_area_stretch": f"{float(best['max_area_stretch']):.3g}"})
            out.append(q)
    results.write_rows(path, ["sweep", "case", "eps", "runs", "ok", "contact", "mesh", "collapse",
                              "solver_failure", "f_fastest_MHz", "u_fastest_m_per_s",
                              "u_uncertainty_m_per_s", "settled", "V_max", "max_area_stretch"],
                       out)


def write_drives(rows, path):
    """Per map (rows: map_points): its fastest ok run, and its fastest ok run
    whose four neighbours on the grid (the next frequency and amplitude up
    and down) ran and are ok (drives.csv): a drive at which a small change
    of frequency or amplitude stays inside the ok region, the drive of a
    shell grid."""
    out = []
    for case in sorted({r["case"] for r in rows}):
        sweep = f"case-{case}"
        at = {(float(r["f_MHz"]), float(r["eps"])): r for r in rows if r["case"] == case}
        fs, es = sorted({f for f, _ in at}), sorted({e for _, e in at})
        ok = lambda key: key in at and at[key]["status"] == "ok"

        def inside(key):
            i, j = fs.index(key[0]), es.index(key[1])
            return 0 < i < len(fs) - 1 and 0 < j < len(es) - 1 and all(
                ok(k) for k in ((fs[i - 1], key[1]), (fs[i + 1], key[1]),
                                (key[0], es[j - 1]), (key[0], es[j + 1])))
        for drive, keep in (("fastest ok", ok), ("fastest ok inside", lambda k: ok(k) and inside(k))):
            good = [at[k] for k in at if keep(k)]
            if good:
                best = results.fastest(good)
                out.append({"sweep": sweep, "case": best["case"], "drive": drive,
                            "f_MHz": best["f_MHz"], "eps": best["eps"],
                            "u_settled_m_per_s": f"{abs(float(best['u_settled_m_per_s'])):.4g}",
                            "u_uncertainty_m_per_s": f"{float(best['u_uncertainty_m_per_s']):.2g}",
                            "settled": best["settled"]})
    results.write_rows(path, ["sweep", "case", "drive", "f_MHz", "eps", "u_settled_m_per_s",
                              "u_uncertainty_m_per_s", "settled"], out)


def status(row):
    if row["status"] != "ok":
        return row["status"]
    return "collapse" if float(row["V_max"]) >= INERTIAL_VOLUME else "ok"


def ruptured(row):
    """1 if the shell's largest local areal strain exceeds the rupture
    strain, 0 if not, nan where the table has no area stretches."""
    strain = float(row.get("max_area_stretch", "nan")) - 1
    return "nan" if math.isnan(strain) else int(strain > RUPTURE_AREA_STRAIN)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    study = os.path.abspath(sys.argv[1])
    root = os.path.abspath(sys.argv[2] if len(sys.argv) == 3 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    out = []
    for name in sorted(os.listdir(os.path.join(study, "results"))):
        folder = os.path.join(study, "results", name)
        if not os.path.exists(os.path.join(folder, "sweep.csv")):
            continue
        prm = os.path.join(folder, "parameters.prm")
        chi = results.parameter(prm, "Case/Area dilatation modulus chi (N/m)")
        kb = results.parameter(prm, "Case/Bending modulus kb (N m)")
        for r in results.sweep(folder):
            out.append({"case": r["case"], "f_MHz": r["f_MHz"], "eps": r["eps"],
                        "chi_N_per_m": chi, "kb_N_m": kb, "periods_run": r["periods_run"],
                        "u_settled_m_per_s": r["u_settled_m_per_s"],
                        "u_uncertainty_m_per_s": r["u_uncertainty_m_per_s"],
                        "settled": r["settled"], "status": status(r), "ruptured": ruptured(r),
                        "V_min": r["V_min"],
                        "V_max": r["V_max"], "min_area_stretch": r.get("min_area_stretch", "nan"),
                        "max_area_stretch": r.get("max_area_stretch", "nan"),
                        "run_status": r["status"], "diagnosis": r["diagnosis"],
                        "sweep": name, "u_drift_m_per_s": drift(results.run_folder(folder, r)),
                        "imperfection": imperfection(prm),
                        "folder": folder})
    path = os.path.join(study, "results", "map.csv")
    results.write_rows(path, COLUMNS, out)
    write_against_dense(root, out, os.path.join(study, "results", "map-vs-dense.csv"))
    points = map_points(out)
    write_fastest(points, os.path.join(study, "results", "fastest.csv"))
    write_drives(points, os.path.join(study, "results", "drives.csv"))
    design = [r for r in out if r["sweep"].startswith("design-")]
    if design:
        results.write_rows(os.path.join(study, "results", "design.csv"),
                           ["case", "f_MHz", "eps", "chi_N_per_m", "kb_N_m", "status",
                            "periods_run", "u_settled_m_per_s", "u_uncertainty_m_per_s",
                            "settled", "V_max", "max_area_stretch"],
                           sorted(design, key=lambda r: (r["case"], float(r["chi_N_per_m"]),
                                                         float(r["kb_N_m"]))))
    # A figure per map (its sweep with its extensions), not of the shell grids.
    for case in sorted({r["case"] for r in points}):
        figure([r for r in points if r["case"] == case], case,
               os.path.join(study, "results", f"map-case-{case}.png"))


def figure(rows, case, path):
    """The settled speed over (f, eps) as filled contours, the runs by
    status, the boundary of the ok runs and the fastest ok run."""
    import numpy as np
    plt = results.pyplot()
    fs = sorted({float(r["f_MHz"]) for r in rows})
    es = sorted({float(r["eps"]) for r in rows})
    u = np.full((len(es), len(fs)), np.nan)
    ok = np.zeros((len(es), len(fs)))
    intact = np.zeros((len(es), len(fs)))
    for r in rows:
        i, j = es.index(float(r["eps"])), fs.index(float(r["f_MHz"]))
        if r["run_status"] == "ok":
            u[i, j] = abs(float(r["u_settled_m_per_s"]))
        ok[i, j] = r["status"] == "ok"
        intact[i, j] = r["status"] == "ok" and r["ruptured"] == 0
    fig, ax = plt.subplots(figsize=(6.5, 5))
    if len(fs) > 1 and len(es) > 1:
        # Logarithmic levels from 1 mm/s (the settling rule's floor): the
        # speeds span five decades.
        from matplotlib.colors import LogNorm
        top = max(np.nanmax(u), 2e-3)
        levels = np.logspace(-3, np.log10(top), 13)
        c = ax.contourf(fs, es, np.ma.masked_invalid(np.clip(u, 1e-3, None)), levels=levels,
                        norm=LogNorm(), cmap="viridis")
        fig.colorbar(c, ax=ax, label="settled speed (m/s)", format="%.3g")
        ax.contour(fs, es, ok, levels=[0.5], colors="r", linewidths=1.5)
        if intact.any() and not intact.all():
            ax.contour(fs, es, intact, levels=[0.5], colors="orange", linestyles="--")
    marks = {"ok": ("o", "k"), "collapse": ("^", "r"), "contact": ("x", "r"),
             "mesh": ("s", "m"), "solver failure": ("d", "k")}
    for s, (m, col) in marks.items():
        pts = [(float(r["f_MHz"]), float(r["eps"])) for r in rows if r["status"] == s]
        if pts:
            ax.plot(*zip(*pts), m, color=col, ms=4, mfc="w" if s == "ok" else col,
                    ls="none", label=s, clip_on=False)
    good = [r for r in rows if r["status"] == "ok"]
    if good:
        best = results.fastest(good)
        ax.plot(float(best["f_MHz"]), float(best["eps"]), "*", color="gold", ms=14,
                mec="k", label="fastest ok: %.3g m/s" % abs(float(best["u_settled_m_per_s"])))
    pad = lambda v: 0.5 * (v[-1] - v[0]) / max(1, len(v) - 1) if len(v) > 1 else 0.1
    ax.set_xlim(fs[0] - pad(fs), fs[-1] + pad(fs))
    ax.set_ylim(es[0] - pad(es), es[-1] + pad(es))
    ax.set_xlabel("f (MHz)")
    ax.set_ylabel("forcing amplitude eps")
    strain = (f"dashed orange: areal strain {RUPTURE_AREA_STRAIN:.0%}" if intact.any() else
              f"every run beyond {RUPTURE_AREA_STRAIN:.0%} areal strain")
    ax.set_title(f"Case {case}: settled speed; red: edge of the ok runs;\n{strain}", fontsize=9)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=4)
    results.finish(fig, path)


if __name__ == "__main__":
    main()
