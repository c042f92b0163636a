#!/usr/bin/python3
"""Settling of the mean speed: the per-period speeds of longer runs
(each a folder with periods.csv, named like case-I-f1.6MHz-20periods), the
mean and spread over the second half of the first ten periods against
those over periods 11 to the end, and the means over periods 11-14 and
17-20 (equal if the speed has settled; blocks of an even number of
periods, so that a period-doubled response is averaged over whole
cycles). Writes DIR/settling.csv,
DIR/settling.png (runs named -30periods add the mean of periods 21-30)
and DIR/sweep-case-<case>-peak.csv (the runs' sweep.csv
rows: the tables of prm/sweep-case-{I,II}-frequency-peak.prm); with the sweeps' sweep.csv files also
DIR/speed_vs_frequency_settled.png, the ten-period sweep beside the
periods 11-20 means of the longer runs, and
DIR/settling-ten-period-runs.csv, the two-period means of periods 7-8
and 9-10 of every ten-period run and their relative change.

    plot_settling.py DIR [sweep.csv ...]
"""
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

plt = results.pyplot()


def frequency_of(run):
    """The forcing frequency (MHz) in a run's name, case-I-f1.6MHz-20periods."""
    return float(run.split("-f")[1].split("MHz")[0])


def finish(fig, ax, path):
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    results.finish(fig, path, dpi=110)


d = sys.argv[1]
runs = sorted(r for r in os.listdir(d) if os.path.exists(os.path.join(d, r, "periods.csv")))
fig, ax = plt.subplots(figsize=(7, 4.5))
with open(os.path.join(d, "settling.csv"), "w") as out:
    out.write("run,periods,u_mean_6_10,u_std_6_10,u_mean_11_end,u_std_11_end,"
              "u_mean_11_14,u_mean_17_20,u_std_pairs_11_end,u_mean_21_30\n")
    for k, run in enumerate(runs):
        rows = results.rows(os.path.join(d, run, "periods.csv"))
        u = [float(r["u_mean_m_per_s"]) for r in rows]
        first, later = u[5:10], u[10:]
        stats = [statistics.mean(first), statistics.stdev(first)] if len(first) == 5 else [float("nan")] * 2
        stats += [statistics.mean(later), statistics.stdev(later)] if len(later) > 1 else [float("nan")] * 2
        halves = [statistics.mean(u[a:b]) if len(u) >= b else float("nan")
                  for a, b in ((10, 14), (16, 20))]
        # Spread of the two-period means: a period-doubled response
        # alternates from one period to the next, its pairs do not.
        pairs = [(u[j] + u[j + 1]) / 2 for j in range(10, len(u) - 1, 2)]
        pair_std = statistics.stdev(pairs) if len(pairs) > 1 else float("nan")
        late = statistics.mean(u[20:30]) if len(u) >= 30 else float("nan")
        out.write("%s,%d,%.6g,%.3g,%.6g,%.3g,%.6g,%.6g,%.3g,%.6g\n"
                  % (run, len(u), *stats, *halves, pair_std, late))
        ax.plot(range(1, len(u) + 1), u, marker="o", ms=3, color=f"C{k}", label=run)
# The longer runs as the sweep tables of the peak studies
# (prm/sweep-case-{I,II}-frequency-peak.prm): DIR/sweep-case-<case>-peak.csv.
by_case = {}
for run in runs:
    p = os.path.join(d, run, "sweep.csv")
    if run.endswith("-20periods") and os.path.exists(p):
        with open(p) as f:
            header = f.readline()
            for line in f:
                by_case.setdefault(line.split(",")[0], [header]).append(line)
for case, lines in by_case.items():
    body = sorted(lines[1:], key=lambda l: float(l.split(",")[1]))
    with open(os.path.join(d, f"sweep-case-{case}-peak.csv"), "w") as f:
        f.writelines([lines[0]] + body)
ax.axvspan(5.5, 10.5, color="0.9", label="periods 6-10 (the 10-period mean)")
ax.set_xlabel("period")
ax.set_ylabel("period mean speed (m/s), + toward the dimple")
finish(fig, ax, os.path.join(d, "settling.png"))
print(open(os.path.join(d, "settling.csv")).read())

if len(sys.argv) > 2:
    # The ten-period runs of the sweeps: the two-period means of periods
    # 7-8 and 9-10 (whole cycles also for a period-doubled response); their
    # relative change says whether ten periods have settled the speed.
    with open(os.path.join(d, "settling-ten-period-runs.csv"), "w") as out:
        out.write("case,f_MHz,periods,u_mean_6_10,u_pair_7_8,u_pair_9_10,relative_change\n")
        for f in sys.argv[2:]:
            for r in results.rows(f):
                folder = os.path.join(os.path.dirname(f), "f%gMHz-eps%g" % (float(r["f_MHz"]), float(r["eps"])))
                rows = results.rows(os.path.join(folder, "periods.csv"))
                u = [float(x["u_mean_m_per_s"]) for x in rows]
                if len(u) < 10:
                    out.write("%s,%s,%d,nan,nan,nan,nan\n" % (r["case"], r["f_MHz"], len(u)))
                    continue
                a, b = statistics.mean(u[6:8]), statistics.mean(u[8:10])
                out.write("%s,%s,%d,%.4g,%.4g,%.4g,%.3f\n" % (r["case"], r["f_MHz"], len(u),
                          statistics.mean(u[5:10]), a, b, (b - a) / max(abs(b), 1e-300)))
    settled = results.rows(os.path.join(d, "settling.csv"))
    sweeps = [results.rows(f) for f in sys.argv[2:]]
    fig, axes = plt.subplots(1, len(sweeps), figsize=(6 * len(sweeps), 4.3), squeeze=False)
    for ax, sweep in zip(axes[0], sweeps):
        case = sweep[0]["case"]
        f = [float(r["f_MHz"]) for r in sweep]
        u = [float(r["u_mean_m_per_s"]) for r in sweep]
        ax.plot(f, u, "o-", color="0.5", label="10 periods: mean of periods 6-10")
        cut = [(float(r["f_MHz"]), float(r["u_mean_m_per_s"]), r["periods_run"])
               for r in sweep if r["status"] != "ok"]
        for fc, uc, n in cut:
            ax.plot(fc, uc, "x", color="k", ms=9,
                    label=f"10-period run stopped at period {n} (self-contact)")
        pts = []
        for r in settled:
            name = r["run"]
            if not name.startswith(f"case-{case}-f") or not name.endswith("-20periods") \
                    or int(r["periods"]) < 20:
                continue
            pts.append((frequency_of(name),
                        float(r["u_mean_11_end"]), float(r["u_std_pairs_11_end"])))
        pts.sort()
        if pts:
            ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts],
                        fmt="s-", color="C3", capsize=3,
                        label="20 periods: mean of periods 11-20 (bar: spread of its two-period means)")
        longer = sorted((frequency_of(r["run"]), float(r["u_mean_21_30"]))
                        for r in settled
                        if r["run"].startswith(f"case-{case}-f") and r["run"].endswith("-30periods"))
        if longer:
            ax.plot([p[0] for p in longer], [p[1] for p in longer], "D", color="C0", ms=7,
                    label="30 periods: mean of periods 21-30")
        stopped = [r for r in settled if r["run"].startswith(f"case-{case}-f") and int(r["periods"]) < 20]
        for r in stopped:
            ax.plot(frequency_of(r["run"]), float(r["u_mean_11_end"]), "v", color="C3", ms=8,
                    label=f"stopped by self-contact at period {r['periods']}")
        ax.set_title(f"Case {case}: speed against frequency, by run length")
        ax.set_xlabel("frequency (MHz)")
        ax.set_ylabel("mean speed (m/s), + toward the dimple")
        finish(fig, ax, os.path.join(d, "speed_vs_frequency_settled.png"))
