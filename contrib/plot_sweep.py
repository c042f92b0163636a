#!/usr/bin/python3
"""Figures of a sweep (mbshell-sweep): speed against amplitude and against
frequency (u_mean with u_std as the error bar, u_last marked), the
per-period speeds of every run, and the dominant mode against frequency.

Usage: plot_sweep.py sweep-dir   (writes the PNGs into sweep-dir)
"""
import collections
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results

plt = results.pyplot()


def main():
    d = sys.argv[1]
    rows = results.sweep(d)
    fs = sorted({float(r["f_MHz"]) for r in rows})
    es = sorted({float(r["eps"]) for r in rows})

    def speed_plot(x_key, group_key, label, png):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        groups = collections.defaultdict(list)
        for r in rows:
            if r["status"] == "ok":
                groups[float(r[group_key])].append(r)
        for k, (g, rs) in enumerate(sorted(groups.items())):
            rs.sort(key=lambda r: float(r[x_key]))
            x = [float(r[x_key]) for r in rs]
            u = [1e3 * float(r["u_mean_m_per_s"]) for r in rs]
            s = [1e3 * float(r["u_std_m_per_s"]) for r in rs]
            ax.errorbar(x, u, yerr=s, marker="o", capsize=3, color=f"C{k}",
                        label=f"{group_key} = {g:g}: mean of the second half")
            ax.plot(x, [1e3 * float(r["u_last_m_per_s"]) for r in rs], "x",
                    color=f"C{k}", label=f"{group_key} = {g:g}: last period")
        # Runs that stopped early (self-contact, solver failure): the mean
        # of the second half of the periods they ran, drawn apart.
        stopped = [r for r in rows if r["status"] != "ok" and int(r["periods_run"]) > 1]
        if stopped:
            ax.plot([float(r[x_key]) for r in stopped],
                    [1e3 * float(r["u_mean_m_per_s"]) for r in stopped], "v",
                    mfc="none", mec="r", ms=9,
                    label="stopped early (" + ", ".join(sorted({r["status"] for r in stopped})) +
                    "): periods run")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel(label)
        ax.set_ylabel("mean speed (mm/s), + toward the dimple (north)")
        ax.set_title(f"Case {rows[0]['case']}: swimming speed")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        results.finish(fig, os.path.join(d, png), dpi=110)

    if len(es) > 1:
        speed_plot("eps", "f_MHz", "forcing amplitude eps", "speed_vs_amplitude.png")
    if len(fs) > 1:
        speed_plot("f_MHz", "eps", "forcing frequency (MHz)", "speed_vs_frequency.png")
        fig, ax = plt.subplots(figsize=(7, 3.5))
        for r in rows:
            ax.scatter(float(r["f_MHz"]), float(r["eps"]),
                       c=f"C{int(r['dominant_mode'])}", s=60,
                       marker="s" if r["buckled"] == "1" else "o")
            ax.annotate(f"P{r['dominant_mode']}", (float(r["f_MHz"]), float(r["eps"])),
                        fontsize=7, xytext=(4, 4), textcoords="offset points")
        ax.set_xlabel("forcing frequency (MHz)")
        ax.set_ylabel("eps")
        ax.set_title("dominant mode (square: buckled)")
        results.finish(fig, os.path.join(d, "dominant_mode.png"), dpi=110)
    # Per-period speeds of every run.
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, r in enumerate(rows):
        run = os.path.join(d, f"f{r['f_MHz']}MHz-eps{r['eps']}", "periods.csv")
        if not os.path.exists(run):
            continue
        p = results.rows(run)
        ax.plot([int(x["period"]) for x in p], [1e3 * float(x["u_mean_m_per_s"]) for x in p],
                marker="o", ms=3, color=f"C{k}",
                label=f"f = {float(r['f_MHz']):g} MHz, eps = {float(r['eps']):g}")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("period")
    ax.set_ylabel("period mean speed (mm/s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    results.finish(fig, os.path.join(d, "period_speeds.png"), dpi=110)


if __name__ == "__main__":
    main()
