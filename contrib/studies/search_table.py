#!/usr/bin/python3
"""The tables of the optimum search study (studies/optimum-search/README.md)
from the committed results only: for each case and defect searched, the
search's answer (optimum.csv), the runs and periods it took, the runs it
took to bound the optimum as closely as the dense sweeps' spacing does
(0.1 and 0.05 MHz, read off search.csv's bracket after every round), and
the dense sweeps of studies/defects beside it (their settled-speeds.csv:
runs, periods, the fastest ok run). Writes STUDY/results/searches.csv,
STUDY/results/common-frequencies.csv (the search's runs at a frequency the
dense sweeps also ran, both settled speeds side by side),
STUDY/results/resolution.csv (a search's runs made again with another
number of shell elements, results/case-C-DEFECT-Nel, beside the search's
own) and draws STUDY/results/search-vs-sweep.png.

Usage: search_table.py [ROOT]   (ROOT: the repository, default ../..)
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results  # noqa: E402

DEFECTS = ["literal", "cusp", "wide-deep"]


def runs_to_bound(search, width):
    """The runs made up to the first round after which both sides of the
    fastest run are within width (None if no round reaches it)."""
    by_round = {}
    for r in search:
        by_round.setdefault(int(r["round"]), []).append(r)
    made = 0
    for k in sorted(by_round):
        made += len(by_round[k])
        last = by_round[k][-1]
        lo, best, hi = (float(last[c]) for c in ("lower_MHz", "best_MHz", "upper_MHz"))
        if last["state"] != "no feasible point" and max(best - lo, hi - best) <= width + 1e-9:
            return made
    return None


def bracket(folder):
    """Sweep/Search/Bracket (MHz) of the search's parameters.prm."""
    lo, hi = results.parameter(os.path.join(folder, "parameters.prm"),
                               "Sweep/Search/Bracket (MHz)").split(",")
    return float(lo), float(hi)


def dense(root, case, defect):
    """The dense sweeps' rows of studies/defects/results/settled-speeds.csv."""
    path = os.path.join(root, "studies", "defects", "results", "settled-speeds.csv")
    return [r for r in results.rows(path) if r["case"] == case and r["defect"] == defect]


def beside_dense(row, prefix, u, du, dense_row):
    """row extended by a run of a study (prefix_status, _periods, _u_m_per_s,
    _uncertainty_m_per_s from its sweep.csv row) and the dense sweeps' run
    at its frequency, and whether their settled speeds (magnitudes) agree
    within the sum of their settling uncertainties."""
    u_d, du_d = abs(float(dense_row["u_settled_m_per_s"])), float(dense_row["u_uncertainty_m_per_s"])
    row.update({
        f"{prefix}_status": row.pop("status"), f"{prefix}_periods": row.pop("periods_run"),
        f"{prefix}_u_m_per_s": f"{u:.5g}", f"{prefix}_uncertainty_m_per_s": f"{du:.2g}",
        "dense_status": dense_row["status"], "dense_periods": dense_row["periods"],
        "dense_u_m_per_s": f"{u_d:.5g}", "dense_uncertainty_m_per_s": f"{du_d:.2g}",
        "within_uncertainties": int(abs(u - u_d) <= du + du_d + 1e-12)})
    return row


def searches(study):
    """(case, defect, folder) of every search in STUDY/results
    (case-C-DEFECT), in the order of the cases and defects."""
    for case in ("I", "II"):
        for defect in DEFECTS:
            folder = os.path.join(study, "results", f"case-{case}-{defect}")
            if os.path.exists(os.path.join(folder, "optimum.csv")):
                yield case, defect, folder


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    study = os.path.join(root, "studies", "optimum-search")
    table, common, curves = [], [], []
    for case, defect, folder in searches(study):
        opt = results.rows(os.path.join(folder, "optimum.csv"))[0]
        search = results.rows(os.path.join(folder, "search.csv"))
        sweep = results.rows(os.path.join(folder, "sweep.csv"))
        d = dense(root, case, defect)
        ok = [r for r in d if r["status"] == "ok"]
        fastest = results.fastest(ok)
        f_best = float(opt["f_best_MHz"])
        table.append({
            "case": case, "defect": defect, "state": opt["state"],
            "bracket_MHz": "%g-%g" % bracket(folder),
            "runs": opt["runs"], "rounds": opt["rounds"],
            "periods": sum(int(r["periods_run"]) for r in sweep),
            "settled_runs": sum(int(r["settled"]) for r in sweep),
            "failed_runs": sum(r["status"] != "ok" for r in sweep),
            "f_best_MHz": opt["f_best_MHz"],
            "u_best_m_per_s": f"{float(opt['u_best_m_per_s']):.4g}",
            "u_uncertainty_m_per_s": f"{float(opt['u_uncertainty_m_per_s']):.2g}",
            "best_settled": opt["settled"],
            "lower_MHz": opt["lower_MHz"], "upper_MHz": opt["upper_MHz"],
            "f_parabola_MHz": f"{float(opt['f_parabola_MHz']):.3f}",
            "f_indistinct_MHz": f"{opt['f_indistinct_lower_MHz']}-{opt['f_indistinct_upper_MHz']}",
            "runs_to_0.1_MHz": runs_to_bound(search, 0.1),
            "runs_to_0.05_MHz": runs_to_bound(search, 0.05),
            "dense_runs": len(d),
            "dense_periods": sum(int(r["periods"]) for r in d),
            "dense_f_opt_MHz": fastest["f_MHz"],
            "dense_u_opt_m_per_s": f"{float(fastest['u_settled_m_per_s']):.4g}",
            "dense_u_uncertainty_m_per_s": f"{float(fastest['u_uncertainty_m_per_s']):.2g}",
            "f_best_minus_dense_MHz": f"{f_best - float(fastest['f_MHz']):+.3f}",
        })
        by_f = {float(r["f_MHz"]): r for r in d}
        for r in search:
            f = float(r["f_MHz"])
            if f in by_f:
                common.append(beside_dense(
                    {"case": case, "defect": defect, "f_MHz": r["f_MHz"],
                     "status": r["status"], "periods_run": r["periods_run"]}, "search",
                    float(r["u_objective_m_per_s"]), float(r["u_uncertainty_m_per_s"]),
                    by_f[f]))
        curves.append((case, defect, d, search, bracket(folder)))
    columns = ["case", "defect", "state", "bracket_MHz", "runs", "rounds", "periods",
               "settled_runs", "failed_runs", "f_best_MHz", "u_best_m_per_s",
               "u_uncertainty_m_per_s", "best_settled", "lower_MHz", "upper_MHz",
               "f_parabola_MHz", "f_indistinct_MHz", "runs_to_0.1_MHz", "runs_to_0.05_MHz",
               "dense_runs", "dense_periods", "dense_f_opt_MHz", "dense_u_opt_m_per_s",
               "dense_u_uncertainty_m_per_s", "f_best_minus_dense_MHz"]
    results.write_rows(os.path.join(study, "results", "searches.csv"), columns, table)
    common_columns = ["case", "defect", "f_MHz", "search_status", "search_periods",
                      "search_u_m_per_s", "search_uncertainty_m_per_s", "dense_status",
                      "dense_periods", "dense_u_m_per_s", "dense_uncertainty_m_per_s",
                      "within_uncertainties"]
    results.write_rows(os.path.join(study, "results", "common-frequencies.csv"), common_columns,
                       common)
    resolution_columns = ["case", "defect", "f_MHz", "elements", "status", "periods_run",
                          "settled", "u_settled_m_per_s", "u_uncertainty_m_per_s", "min_gap_um",
                          "max_area_stretch", "search_elements", "search_u_m_per_s",
                          "search_uncertainty_m_per_s", "relative_difference"]
    results.write_rows(os.path.join(study, "results", "resolution.csv"), resolution_columns,
                       resolution(study))
    figure(curves, os.path.join(study, "results", "search-vs-sweep.png"))


def elements(folder):
    """Shell/Number of elements of a results folder's parameters.prm."""
    return int(results.parameter(os.path.join(folder, "parameters.prm"),
                                 "Shell/Number of elements"))


def resolution(study):
    """The rows of resolution.csv: every results/case-C-DEFECT-Nel run
    beside the search's run at its frequency."""
    out = []
    for case in ("I", "II"):
        for defect in DEFECTS:
            base = os.path.join(study, "results", f"case-{case}-{defect}")
            if not os.path.exists(os.path.join(base, "sweep.csv")):
                continue
            own = {r["f_MHz"]: r for r in results.sweep(base)}
            for name in sorted(os.listdir(os.path.join(study, "results"))):
                folder = os.path.join(study, "results", name)
                if not (name.startswith(f"case-{case}-{defect}-") and name.endswith("el")):
                    continue
                for r in results.sweep(folder):
                    s = own.get(r["f_MHz"])
                    u, us = abs(float(r["u_settled_m_per_s"])), abs(float(s["u_settled_m_per_s"]))
                    out.append({
                        "case": case, "defect": defect, "f_MHz": r["f_MHz"],
                        "elements": elements(folder), "status": r["status"],
                        "periods_run": r["periods_run"], "settled": r["settled"],
                        "u_settled_m_per_s": f"{u:.4g}",
                        "u_uncertainty_m_per_s": f"{float(r['u_uncertainty_m_per_s']):.2g}",
                        "min_gap_um": f"{float(r['min_gap_um']):.3g}",
                        "max_area_stretch": f"{float(r['max_area_stretch']):.3g}",
                        "search_elements": elements(base), "search_u_m_per_s": f"{us:.4g}",
                        "search_uncertainty_m_per_s": f"{float(s['u_uncertainty_m_per_s']):.2g}",
                        "relative_difference": f"{(u - us) / us:+.3f}" if us > 0 else "nan",
                    })
    return out


def figure(curves, path):
    """Per search: the dense sweep's settled speeds (line) and the search's
    runs with their settling uncertainty (numbered by round; failed runs as
    crosses on the axis); the shaded band is the final bracket."""
    if not curves:
        return
    plt = results.pyplot()
    cols = min(2, len(curves))
    rows = (len(curves) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.8 * rows), squeeze=False)
    for ax in axes.flat[len(curves):]:
        ax.set_visible(False)
    for ax, (case, defect, d, search, (lo, hi)) in zip(axes.flat, curves):
        pts = sorted((float(r["f_MHz"]), abs(float(r["u_settled_m_per_s"])), r["status"]) for r in d)
        # The line breaks at failed runs: no speed between them.
        pieces, piece = [], []
        for f, u, s in pts:
            if s == "ok":
                piece.append((f, u))
            elif piece:
                pieces.append(piece)
                piece = []
        pieces.append(piece)
        for k, piece in enumerate(p for p in pieces if p):
            ax.plot(*zip(*piece), ".-", color="0.6", label="dense sweep" if k == 0 else None)
        for f, u, s in pts:
            if s != "ok":
                ax.plot(f, 0, "x", color="0.6")
        for r in search:
            f, u = float(r["f_MHz"]), float(r["u_objective_m_per_s"])
            if r["status"] == "ok":
                du = float(r["u_uncertainty_m_per_s"])
                ax.errorbar(f, u, yerr=0 if math.isnan(du) else du, fmt="o", color="C0", ms=4,
                            capsize=2)
                ax.annotate(r["round"], (f, u), textcoords="offset points", xytext=(3, 3), fontsize=7)
            else:
                ax.plot(f, 0, "x", color="C3")
        best = search[-1]
        ax.axvspan(float(best["lower_MHz"]), float(best["upper_MHz"]), color="C0", alpha=0.15)
        ax.set_title(f"Case {case}, {defect}, {lo:g}-{hi:g} MHz")
        ax.set_xlabel("f (MHz)")
        ax.set_ylabel("settled speed (m/s)")
        ax.set_xlim(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))
    axes[0][0].legend(fontsize=7)
    results.finish(fig, path)


if __name__ == "__main__":
    main()
