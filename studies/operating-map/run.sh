#!/bin/bash
# The operating map (README.md beside this file, doc/operating-map.md):
#   map C     the settled speed of the literal defect of Case C over
#             frequency x amplitude, one grid sweep (mbshell-sweep, two
#             ranks), every run until settled (five two-period means
#             within 2 %, 10 to 30 periods):
#               Case I:  0.7-2.5 MHz in 0.2 steps x eps 0.3, 0.6, 0.8, 1.0,
#                        1.2, 1.5
#               Case II: 0.5-1.6 MHz in 0.1 steps x eps 0.2-1.0 in 0.2 steps
#   design C F EPS
#             at the drive F (MHz), EPS: the settled speed against the
#             shell's chi and k_b, 0.5, 1 and 2 times the case's each (a
#             sweep of one run per shell); the drive of the committed
#             grids is results/drives.csv's "fastest ok inside"
#   extend C FREQUENCIES EPS MAX
#             the map's runs at FREQUENCIES (MHz, "1.0, 1.1") and EPS again,
#             until settled with at most MAX periods (the map's first 30
#             periods, then more), for runs the map left unsettled
# then contrib/studies/map_table.py writes results/map.csv and the contour
# figures. The base prm file is the case's frequency sweep
# (prm/sweep-case-C-frequency.prm). WORK (default a new temporary folder)
# keeps the runs; a killed stage continues with the same WORK.
# Usage: studies/operating-map/run.sh map I|II [WORK]
#        studies/operating-map/run.sh design I|II F EPS [WORK]
#        studies/operating-map/run.sh extend I|II FREQUENCIES EPS MAX [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() {
  echo "usage: $0 map I|II [WORK] | design I|II F EPS [WORK] | extend I|II FREQUENCIES EPS MAX [WORK]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
stage=$1 c=$2; shift 2
case $c in I | II) ;; *) usage ;; esac
if [ "$stage" = design ]; then
  [ $# -ge 2 ] || usage
  f=$1 eps=$2; shift 2
elif [ "$stage" = extend ]; then
  [ $# -ge 3 ] || usage
  f=$1 eps=$2 max=$3; shift 3
fi
source "$here/../../contrib/studies/study_setup.sh" "${1:-}"
source "$here/../../contrib/studies/settling_entries.sh"
variant() { # prm in WORK, entries
  local prm=$1; shift
  /usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" "$root/prm/sweep-case-$c-frequency.prm" \
    "$work/$prm" "${settling[@]}" "$@" > /dev/null
}
case $stage in
  map)
    if [ "$c" = I ]; then
      frequencies="0.7, 0.9, 1.1, 1.3, 1.5, 1.7, 1.9, 2.1, 2.3, 2.5"
      amplitudes="0.3, 0.6, 0.8, 1.0, 1.2, 1.5"
    else
      frequencies="0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6"
      amplitudes="0.2, 0.4, 0.6, 0.8, 1.0"
    fi
    variant map-$c.prm "Sweep/Frequencies (MHz)=$frequencies" "Sweep/Amplitudes=$amplitudes"
    RESULTS=results/case-$c "$root/contrib/studies/sweep_study.sh" "$work/map-$c.prm" "$here" "$work/map-$c"
    ;;
  design)
    chi0=$(awk -F= '/Area dilatation modulus chi/ { print $2 + 0 }' "$root/prm/sweep-case-$c-frequency.prm")
    kb0=$(awk -F= '/Bending modulus kb/ { print $2 + 0 }' "$root/prm/sweep-case-$c-frequency.prm")
    # One run per shell, two shells at a time on one rank each.
    n=0
    for x in 0.5 1 2; do
      for y in 0.5 1 2; do
        chi=$(/usr/bin/python3 -c "print($x * $chi0)") kb=$(/usr/bin/python3 -c "print($y * $kb0)")
        name=design-$c-chi$chi-kb$kb
        variant $name.prm "Sweep/Frequencies (MHz)=$f" "Sweep/Amplitudes=$eps" \
          "Case/Area dilatation modulus chi (N/m)=$chi" "Case/Bending modulus kb (N m)=$kb"
        RANKS=1 RESULTS=results/$name "$root/contrib/studies/sweep_study.sh" "$work/$name.prm" \
          "$here" "$work/$name" > "$work/$name.log" &
        n=$((n + 1)); [ $((n % 2)) -eq 0 ] && wait
      done
    done
    wait
    ;;
  extend)
    name=extend-$c-eps$eps
    variant $name.prm "Forcing/Settling/Maximum periods=$max" "Sweep/Frequencies (MHz)=$f" \
      "Sweep/Amplitudes=$eps"
    RESULTS=results/$name "$root/contrib/studies/sweep_study.sh" "$work/$name.prm" "$here" "$work/$name"
    ;;
  *) usage ;;
esac
/usr/bin/python3 "$root/contrib/studies/map_table.py" "$here"
