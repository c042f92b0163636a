#!/bin/bash
# Sweep/Mode = optimum (dynamics/frequency_search.h) on the coarse coupled
# Case I bubble, two periods a run, over [0.3, 0.9] MHz to 0.05 MHz with
# two runs a round, on two ranks:
# * it converges, and search.csv, sweep.csv and optimum.csv agree: every
#   run of the search is a row of sweep.csv and a folder, the best run is
#   the fastest one, and its neighbours are within the tolerance of it;
# * the rounds follow the rule of core/optimum_search.h: the seed is the
#   thirds of the bracket, and every later round halves both sides of the
#   best run of the round before;
# * --resume on one rank runs nothing again and writes the same tables
#   (the runs depend on the results only, not on the ranks);
# * a search stopped after its first round on one rank and resumed ends
#   with the same tables.
set -u
. "$(dirname "$0")/coarse_coupled.sh"
sweep=$1; dimpled=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
fail() { echo "FAILED: $*"; exit 1; }
{ cat "$dimpled"; coarse_coupled_settings
  printf 'subsection Output\n  set Directory = search\n  set Test mode = true\nend\n'
  printf 'subsection Sweep\n  set Case label = I\n  set Mode = optimum\n  subsection Search\n'
  printf '    set Bracket (MHz) = 0.3, 0.9\n    set Tolerance (MHz) = 0.05\n    set Runs per round = 2\n  end\nend\n'; } > search.prm
mpirun -np 2 "$sweep" search.prm > search.log 2>&1 || { cat search.log; fail "the search"; }
/usr/bin/python3 - <<'PY' || fail "the search's tables"
import csv, os
search = list(csv.DictReader(open("search/search.csv")))
sweep = list(csv.DictReader(open("search/sweep.csv")))
opt = list(csv.DictReader(open("search/optimum.csv")))
assert len(opt) == 1 and opt[0]["state"] == "converged", opt
o = opt[0]
assert int(o["runs"]) == len(search) == len(sweep), (o["runs"], len(search), len(sweep))
assert sorted(float(r["f_MHz"]) for r in search) == sorted(float(r["f_MHz"]) for r in sweep)
for r in search:
    assert os.path.isdir(f"search/f{r['f_MHz']}MHz-eps0.8"), r["f_MHz"]
u = {float(r["f_MHz"]): float(r["u_objective_m_per_s"]) for r in search}
best = max(u, key=u.get)
assert float(o["f_best_MHz"]) == best, (o["f_best_MHz"], best)
lo, hi = float(o["lower_MHz"]), float(o["upper_MHz"])
assert best - lo <= 0.05 + 1e-9 and hi - best <= 0.05 + 1e-9, (lo, best, hi)
# The rounds: the seed at the thirds, then the midpoints of both sides.
rounds = {}
for r in search:
    rounds.setdefault(int(r["round"]), []).append(float(r["f_MHz"]))
assert sorted(rounds[1]) == [0.5, 0.7], rounds[1]
pts = {0.3: None, 0.9: None}
known = sorted(rounds[1])
for k in sorted(rounds)[1:]:
    prev = [r for r in search if int(r["round"]) == k - 1][0]
    l, b, h = float(prev["lower_MHz"]), float(prev["best_MHz"]), float(prev["upper_MHz"])
    want = sorted(round(x, 3) for x in ((l + b) / 2, (b + h) / 2) if abs(x - b) > 0)
    assert sorted(rounds[k]) == want, (k, rounds[k], want)
print("search:", len(search), "runs in", len(rounds), "rounds, best", best, "in", lo, hi)
PY
cp search/search.csv search-first.csv; cp search/optimum.csv optimum-first.csv
"$sweep" --resume search.prm > resume.log 2>&1 || { cat resume.log; fail "the resumed search"; }
grep -q "resuming from" resume.log && fail "a finished run was run again"
[ "$(grep -c 'finished before, skipped' resume.log)" -eq "$(tail -n +2 search-first.csv | wc -l)" ] ||
  fail "not every run was skipped: $(grep -c skipped resume.log)"
cmp -s search/search.csv search-first.csv || fail "the resumed search.csv differs"
cmp -s search/optimum.csv optimum-first.csv || fail "the resumed optimum.csv differs"
# On one rank, stopped (SIGTERM) once its first round is written, then
# resumed: the same runs and tables as on two ranks.
sed 's#set Directory = search#set Directory = stopped#' search.prm > stopped.prm
"$sweep" stopped.prm > stopped.log 2>&1 &
pid=$!
for i in $(seq 600); do [ -f stopped/search.csv ] && break; sleep 0.1; done
kill -TERM $pid; wait $pid && fail "the stopped search ended with status 0"
awk -F, 'NR > 1 && $3 == "converged"' stopped/optimum.csv 2>/dev/null | grep -q . &&
  fail "the search ended before it was stopped"
"$sweep" --resume stopped.prm > stopped-resume.log 2>&1 || { cat stopped-resume.log; fail "the resumed killed search"; }
cmp -s stopped/search.csv search-first.csv || fail "the killed and resumed search.csv differs: $(diff stopped/search.csv search-first.csv)"
cmp -s stopped/optimum.csv optimum-first.csv || fail "the killed and resumed optimum.csv differs"
echo "optimum_search: ok"
