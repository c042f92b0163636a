#!/bin/bash
# Runs through self-contact with the contact barrier (doc/contact.md):
# * sweep: the Case II sweep through contact, prm/sweep-case-II-contact.prm:
#   eps = 0.6 at 0.8 to 1.2 MHz, thirty periods, d_hat = d_eff, on two
#   ranks (mpirun -np 2), into results/sweep-case-II/ (the sweep's
#   parameters.prm and sweep.csv; each run's folder the same
#   parameters.prm, its row run.csv, periods.csv, contact.csv and
#   energy.csv); about 40 min;
# * runs: Case II at 1.0 MHz (prm/dynamics-case-II-1.0MHz-contact.prm) for
#   thirty periods with the gap d_hat at 0.5 and 2 times the effective
#   thickness, and for twenty with d_hat = d_eff and the time step halved
#   (T/500); Case I at its swimming peak, 1.7 MHz, driven harder,
#   eps = 1.2 (prm/dynamics-case-I-1.7MHz-peak.prm with the barrier),
#   twenty periods; about 45 min.
# Two runs at a time, each pinned to a core with one BLAS thread; copies
# each run's parameters.prm, periods.csv, contact.csv and energy.csv into
# results/<run>/ beside this file. About 23 s a period at T/250 on one
# core. A second call with the same WORK continues from the checkpoints
# there (finished runs only write their outputs again).
# Usage: studies/self-contact/run.sh [WORK [sweep|runs]] (both by default)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
part=${2:-all}
case $part in sweep | runs | all) ;; *)
  echo "run.sh: part '$part' is not one of sweep, runs, all" >&2
  exit 2
  ;;
esac
run() { # name core base.prm overrides...
  local name=$1 core=$2 base=$3
  shift 3
  /usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" "$base" \
    "$work/$name.prm" "$@" "Output/Directory=$name"
  # A run with a checkpoint in WORK continues from it (a finished one only
  # writes its final outputs again).
  local resume=""
  [ -f "$work/$name/checkpoint.bin" ] && resume=--resume
  (cd "$work" && taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
     "$root/build/mbshell-dynamics" $resume "$name.prm" > "$name.log")
  local out="$here/results/$name"
  rm -rf "$out"; mkdir -p "$out"
  cp "$work/$name"/{parameters.prm,periods.csv,contact.csv,energy.csv} "$out/"
}
case_II=$root/prm/dynamics-case-II-1.0MHz-contact.prm
case_I=$root/prm/dynamics-case-I-1.7MHz-peak.prm
if [ "$part" != runs ]; then
  # The sweep through contact, one run per rank.
  sweep=sweep-case-II
  /usr/bin/python3 "$root/contrib/benchmarks/prm_variant.py" \
    "$root/prm/sweep-case-II-contact.prm" "$work/$sweep.prm" "Output/Directory=$sweep"
  resume=""
  [ -d "$work/$sweep" ] && resume=--resume # finished runs are kept
  # Exit status 3: a run failed; its row says why.
  (cd "$work" && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
     OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
     mpirun -np 2 "$root/build/mbshell-sweep" $resume "$sweep.prm" > "$sweep.log") ||
    [ $? -eq 3 ]
  out="$here/results/$sweep"
  rm -rf "$out"; mkdir -p "$out"
  cp "$work/$sweep"/{parameters.prm,sweep.csv} "$out/"
  for folder in "$work/$sweep"/f*MHz-eps*/; do
    name=$(basename "$folder")
    mkdir -p "$out/$name"
    # The file the run was made with: the sweep's (mbshell-sweep runs it).
    cp "$work/$sweep/parameters.prm" "$folder"/{run.csv,periods.csv,contact.csv,energy.csv} \
      "$out/$name/"
  done
fi
[ "$part" = sweep ] && exit 0
# Thirty periods, as the sweep's run with d_hat = d_eff: its speed settles
# only from period 21 on.
run case-II-f1.0MHz-gap0.5 0 "$case_II" "Contact/Gap=0.5" \
  "Forcing/Duration in periods=30" & first=$!
run case-II-f1.0MHz-gap2 1 "$case_II" "Contact/Gap=2" \
  "Forcing/Duration in periods=30" & second=$!
wait "$first"; wait "$second"
# The time step halved (T/500), d_hat = d_eff.
dt=0.012566370614359 # 2 pi / 500
run case-II-f1.0MHz-gap1-T500 0 "$case_II" "Time stepping/Initial step=$dt" \
  "Time stepping/Maximum step=$dt" & first=$!
# Beside it Case I at 1.7 MHz (with the Newton tolerance its results were
# made with; the peak prm now sets 1e-5).
run case-I-f1.7MHz-eps1.2 1 "$case_I" "Forcing/Amplitude=1.2" \
  "Forcing/Duration in periods=20" "Contact/Self-contact=barrier" \
  "Flow/Newton tolerance=1e-6" & second=$!
wait "$first"; wait "$second"
