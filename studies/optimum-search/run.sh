#!/bin/bash
# The search for the fastest frequency (README.md beside this file;
# doc/sweeps.md, "Finding the optimum"): mbshell-sweep in Sweep/Mode =
# optimum on two ranks, two runs a round, to 0.02 MHz, every island of ok
# runs between failed ones (Sweep/Search/Islands = every), over the bracket of
# the case (Case I 1.2-2.2 MHz, Case II 0.6-1.3 MHz), every run until its
# speed has settled by the rule of studies/defects (five two-period means
# within 2 %, at least 10 and at most 30 periods). The base prm file is
# the case's frequency sweep (prm/sweep-case-C-frequency.prm, the dense
# sweeps' own) with the defect's Imperfection entries.
# Results: results/case-C-DEFECT/ (search.csv, optimum.csv, sweep.csv, the
# runs' periods and parameters). WORK (default a new temporary folder)
# keeps the runs; a killed search continues with the same WORK.
# With ELEMENTS=N and FREQUENCIES="F1, F2, ..." in the environment, the
# runs of the search at those frequencies again with N shell elements (a
# grid sweep of the same runs, the resolution check of the optimum),
# results in results/case-C-DEFECT-Nel/.
# Usage: studies/optimum-search/run.sh C DEFECT [WORK]
#   C: I or II; DEFECT: literal, cusp or wide-deep
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() {
  echo "usage: $0 I|II literal|cusp|wide-deep [WORK]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
c=$1 defect=$2; shift 2
case $c in I) bracket="1.2, 2.2" ;; II) bracket="0.6, 1.3" ;; *) usage ;; esac
source "$here/../../contrib/studies/defect_entries.sh"
defect_entries "$c" "$defect" || usage
source "$here/../../contrib/studies/settling_entries.sh"
source "$here/../../contrib/studies/study_setup.sh" "${1:-}"
name=case-$c-$defect
search=("Sweep/Frequencies (MHz)=" "Sweep/Mode=optimum" "Sweep/Search/Bracket (MHz)=$bracket"
  "Sweep/Search/Tolerance (MHz)=0.02" "Sweep/Search/Runs per round=2" "Sweep/Search/Maximum runs=30"
  "Sweep/Search/Islands=every")
if [ -n "${ELEMENTS:-}" ]; then
  name=$name-${ELEMENTS}el
  search=("Sweep/Frequencies (MHz)=$FREQUENCIES" "Shell/Number of elements=$ELEMENTS")
fi
/usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" "$root/prm/sweep-case-$c-frequency.prm" \
  "$work/$name.prm" ${imperfection[@]+"${imperfection[@]}"} "${search[@]}" "${settling[@]}" > /dev/null
RESULTS=results/$name "$root/contrib/studies/sweep_study.sh" "$work/$name.prm" "$here" "$work"
