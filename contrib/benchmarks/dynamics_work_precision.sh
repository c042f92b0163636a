#!/bin/bash
# Work-precision study of the dimpled Case I bubble at 0.5 MHz, eps = 0.8
# (prm/dynamics-case-I-0.5MHz.prm, doc/benchmarks.md): error against wall time for
# the time integrator, the step, the solver settings and the mesh. Not a
# test. Every run is pinned to one core (taskset -c $CORE, default 0) with
# one BLAS thread; run folders go to $WORK (default /tmp/mbshell-wp) and a
# run whose folder holds a wall_time is not repeated, so the study resumes
# after an interruption and runs can be spread over cores by hand
# (CORE=1 contrib/benchmarks/dynamics_work_precision.sh name...). RESULTS
# and FIGURES redirect the tables and the plot (default doc/results and
# doc/figures).
#
# Usage: contrib/benchmarks/dynamics_work_precision.sh [name...]
#   (default: all runs below; the ten-period reference alone takes 20 min,
#   the whole list about 3 h). Then prints the error tables
#   (contrib/benchmarks/work_precision.py) and writes
#   doc/results/work-precision-dynamics-{1,10}periods.csv and
#   doc/figures/work-precision-dynamics.png.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$here/build-benchmark}
work=${WORK:-/tmp/mbshell-wp}
core=${CORE:-0}
results=${RESULTS:-$here/doc/results}   # tables
figures=${FIGURES:-$here/doc/figures}   # plot
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j2 --target mbshell-dynamics > /dev/null
mkdir -p "$work"
cd "$work"
base=$here/prm/dynamics-case-I-0.5MHz.prm

# The first working settings (BDF2, KLU, tight GMRES and Newton).
old=("Time stepping/BDF order=2" "Time stepping/Startup halvings=0"
     "Flow/Direct solver=Amesos_Klu" "Flow/GMRES tolerance=1e-10"
     "Flow/Newton tolerance=1e-9" "Mesh/Growth ratio=1.2" "Mesh/Outer radius=15")
# The fast solver settings.
fast=("Flow/Direct solver=Amesos_Mumps" "Flow/GMRES tolerance=1e-3"
      "Flow/Newton tolerance=1e-4")
medium=("Mesh/Growth ratio=1.2" "Mesh/Outer radius=15")

source "$here/contrib/benchmarks/pinned_run.sh"
run() { # name periods steps-per-period order halvings [overrides...]
  local name=$1 periods=$2 n=$3 order=$4 halvings=$5
  shift 5
  local dt
  dt=$(/usr/bin/python3 -c "import math; print(2 * math.pi / $n)")
  pinned_run "$name" "$base" \
    "Forcing/Duration in periods=$periods" "Time stepping/Adaptive=false" \
    "Time stepping/Initial step=$dt" "Time stepping/Maximum step=$dt" \
    "Time stepping/BDF order=$order" "Time stepping/Startup halvings=$halvings" \
    "$@"
}

declare -A study
# One period against BDF3 at T/500.
study[ref1]='run ref1 1 500 3 4 "${fast[@]}" "Flow/Newton tolerance=1e-6" "${medium[@]}"'
study[old1]='run old1 1 250 2 0 "${old[@]}"'
study[b2_250r]='run b2_250r 1 250 2 3 "${fast[@]}" "${medium[@]}"'
study[b2_500]='run b2_500 1 500 2 3 "${fast[@]}" "${medium[@]}"'
study[b3_100]='run b3_100 1 100 3 3 "${fast[@]}" "${medium[@]}"'
study[b3_150]='run b3_150 1 150 3 3 "${fast[@]}" "${medium[@]}"'
study[b3_200]='run b3_200 1 200 3 4 "${fast[@]}" "${medium[@]}"'
study[b3_200_klu]='run b3_200_klu 1 200 3 4 "${fast[@]}" "Flow/Direct solver=Amesos_Klu" "${medium[@]}"'
study[b3_200_gm10]='run b3_200_gm10 1 200 3 4 "${fast[@]}" "Flow/GMRES tolerance=1e-10" "${medium[@]}"'
study[b3_200_n6]='run b3_200_n6 1 200 3 4 "${fast[@]}" "Flow/Newton tolerance=1e-6" "${medium[@]}"'
study[b3_200_g13]='run b3_200_g13 1 200 3 4 "${fast[@]}" "Mesh/Growth ratio=1.3"'
study[b3_200_r10]='run b3_200_r10 1 200 3 4 "${fast[@]}" "${medium[@]}" "Mesh/Outer radius=10"'
study[b3_200_f48]='run b3_200_f48 1 200 3 4 "${fast[@]}" "${medium[@]}" "Mesh/Interface faces=48" "Shell/Number of elements=24"'
# Ten periods against BDF3 at T/500.
study[ref10]='run ref10 10 500 3 4 "${fast[@]}" "Flow/Newton tolerance=1e-6" "${medium[@]}" "Output/Interval in periods=0.5"'
study[ten_b3_200_g13]='run ten_b3_200_g13 10 200 3 4 "${fast[@]}" "Mesh/Growth ratio=1.3"'
study[ten_b3_250_g13]='run ten_b3_250_g13 10 250 3 4 "${fast[@]}" "Mesh/Growth ratio=1.3"'
study[ten_b3_250_g13r10]='run ten_b3_250_g13r10 10 250 3 4 "${fast[@]}" "Mesh/Growth ratio=1.3" "Mesh/Outer radius=10"'
study[ten_old]='run ten_old 10 250 2 0 "${old[@]}"'
one=(ref1 old1 b2_250r b2_500 b3_100 b3_150 b3_200 b3_200_klu b3_200_gm10
     b3_200_n6 b3_200_g13 b3_200_r10 b3_200_f48)
ten=(ref10 ten_b3_200_g13 ten_b3_250_g13 ten_b3_250_g13r10 ten_old)
if [ $# -gt 0 ]; then run_studies "$@"; else run_studies "${one[@]}" "${ten[@]}"; fi

table() { # output reference runs...
  local out=$1 ref=$2
  shift 2
  local have=()
  for r in "$@"; do [ -f "out-$r/wall_time" ] && have+=("out-$r"); done
  [ -f "out-$ref/wall_time" ] && [ ${#have[@]} -gt 0 ] || return 0
  "$here/contrib/benchmarks/work_precision.py" "out-$ref" "${have[@]}" | tee "$out"
}
mkdir -p "$results" "$figures"
table "$results/work-precision-dynamics-1period.csv" ref1 "${one[@]:1}"
table "$results/work-precision-dynamics-10periods.csv" ref10 "${ten[@]:1}"
/usr/bin/python3 "$here/contrib/benchmarks/plot_work_precision.py" \
  --target-seconds 300 "$figures/work-precision-dynamics.png" \
  "$results/work-precision-dynamics-1period.csv=dimpled Case I, 0.5 MHz, eps = 0.8: one period" \
  "$results/work-precision-dynamics-10periods.csv=dimpled Case I, 0.5 MHz, eps = 0.8: ten periods"
