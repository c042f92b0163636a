#!/bin/bash
# Runs through self-contact with the contact barrier (doc/contact.md):
# * the Case II sweep through contact, prm/sweep-case-II-contact.prm:
#   eps = 0.6 at 1.0 and 1.1 MHz, thirty periods, d_hat = d_eff, on two
#   ranks (mpirun -np 2), into results/sweep-case-II/ (sweep.csv and each
#   run's parameters.prm, periods.csv, contact.csv and energy.csv);
# * Case II at 1.0 MHz for twenty periods (prm/dynamics-case-II-1.0MHz-
#   contact.prm) with the gap d_hat at 0.5 and 2 times the effective
#   thickness, and with d_hat = d_eff and the time step halved (T/500);
# * Case I at its swimming peak, 1.7 MHz, driven harder, eps = 1.2
#   (prm/dynamics-case-I-1.7MHz-peak.prm with the barrier), twenty periods.
# Two runs at a time, each pinned to a core with one BLAS thread; copies
# each run's parameters.prm, periods.csv, contact.csv and energy.csv into
# results/<run>/ beside this file. 8-12 min a run of twenty periods at
# T/250, about 50 min in all.
# Usage: studies/self-contact/run.sh [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
run() { # name core base.prm overrides...
  local name=$1 core=$2 base=$3
  shift 3
  /usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" "$base" \
    "$work/$name.prm" "$@" "Output/Directory=$name"
  (cd "$work" && taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
     "$root/build/mbshell-dynamics" "$name.prm" > "$name.log")
  local out="$here/results/$name"
  rm -rf "$out"; mkdir -p "$out"
  cp "$work/$name"/{parameters.prm,periods.csv,contact.csv,energy.csv} "$out/"
}
case_II=$root/prm/dynamics-case-II-1.0MHz-contact.prm
case_I=$root/prm/dynamics-case-I-1.7MHz-peak.prm
# The sweep through contact, one run per rank.
sweep=sweep-case-II
/usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" \
  "$root/prm/sweep-case-II-contact.prm" "$work/$sweep.prm" "Output/Directory=$sweep"
(cd "$work" && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
   OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
   mpirun -np 2 "$root/build/mbshell-sweep" "$sweep.prm" > "$sweep.log")
out="$here/results/$sweep"
rm -rf "$out"; mkdir -p "$out"
cp "$work/$sweep"/{parameters.prm,sweep.csv} "$out/"
for f in 1.0 1.1; do
  mkdir -p "$out/f${f}MHz-eps0.6"
  cp "$work/$sweep/f${f}MHz-eps0.6"/{parameters.prm,periods.csv,contact.csv,energy.csv} \
    "$out/f${f}MHz-eps0.6/"
done
run case-II-f1.0MHz-gap0.5 0 "$case_II" "Contact/Gap=0.5" & first=$!
run case-II-f1.0MHz-gap2 1 "$case_II" "Contact/Gap=2" & second=$!
wait "$first"; wait "$second"
# The time step halved (T/500), d_hat = d_eff.
dt=0.012566370614359 # 2 pi / 500
run case-II-f1.0MHz-gap1-T500 0 "$case_II" "Time stepping/Initial step=$dt" \
  "Time stepping/Maximum step=$dt" & first=$!
run case-I-f1.7MHz-eps1.2 1 "$case_I" "Forcing/Amplitude=1.2" \
  "Forcing/Duration in periods=20" "Contact/Self-contact=barrier" & second=$!
wait "$first"; wait "$second"
