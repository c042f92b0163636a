#!/bin/bash
# Runs through self-contact with the contact barrier (doc/contact.md):
# Case II at 1.0 MHz, eps = 0.6, twenty periods
# (prm/dynamics-case-II-1.0MHz-contact.prm) with the gap d_hat at 1, 0.5 and
# 2 times the effective thickness, and Case I at its swimming peak, 1.7 MHz,
# driven harder, eps = 1.2 (prm/dynamics-case-I-1.7MHz-peak.prm with the
# barrier), twenty periods; and the first Case II run with the time step
# halved. Two runs at a time, each pinned to a core with
# one BLAS thread; copies each run's parameters.prm, periods.csv and
# contact.csv into results/<run>/ beside this file. About 8-12 min a run.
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
  cp "$work/$name"/{parameters.prm,periods.csv,contact.csv} "$out/"
}
case_II=$root/prm/dynamics-case-II-1.0MHz-contact.prm
case_I=$root/prm/dynamics-case-I-1.7MHz-peak.prm
run case-II-f1.0MHz-gap1 0 "$case_II" & first=$!
run case-II-f1.0MHz-gap0.5 1 "$case_II" "Contact/Gap=0.5" & second=$!
wait "$first"; wait "$second"
run case-II-f1.0MHz-gap2 0 "$case_II" "Contact/Gap=2" & first=$!
run case-I-f1.7MHz-eps1.2 1 "$case_I" "Forcing/Amplitude=1.2" \
  "Forcing/Duration in periods=20" "Contact/Self-contact=barrier" & second=$!
wait "$first"; wait "$second"
# The time step halved (T/500), d_hat = d_eff.
dt=0.012566370614359 # 2 pi / 500
run case-II-f1.0MHz-gap1-T500 0 "$case_II" "Time stepping/Initial step=$dt" \
  "Time stepping/Maximum step=$dt"
