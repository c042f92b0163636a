#!/bin/bash
# Resolution study of the README's main job (not a test): the dimpled Case I
# bubble at 0.5 MHz, eps = 0.8, two periods (prm/dynamics-case-I-0.5MHz-short.prm)
# on three meshes (shell elements / interface faces / first cell
# 16/32/0.06, 32/64/0.03, 64/128/0.015) at the step tolerance 1e-4, and on
# the middle mesh at the tolerance 1e-5. Prints a markdown table
# (contrib/benchmarks/compare_dimpled.py): differences to the finest mesh of
# V/V0, z_cm and a2..a4 over the run, the final drift, steps and wall time.
# Usage: contrib/benchmarks/dimpled_resolution.sh [build-dir]  (about 25 min)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build-benchmark}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j2 --target mbshell-dynamics > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
base=$here/prm/dynamics-case-I-0.5MHz-short.prm
variant() { # name elements faces first-cell tolerance
  sed -e "s/Number of elements = 32/Number of elements = $2/" \
      -e "s/Interface faces      = 64/Interface faces      = $3/" \
      -e "s/First cell thickness = 0.03/First cell thickness = $4/" \
      -e "s/Tolerance    = 1e-4/Tolerance    = $5/" \
      -e "s/output-dynamics-case-I-0.5MHz-short/out-$1/" "$base" > "$1.prm"
  grep -q "Number of elements = $2" "$1.prm" && grep -q "Tolerance    = $5" "$1.prm"
  local start=$(date +%s.%N)
  "$build/mbshell-dynamics" "$1.prm" > "$1.log"
  /usr/bin/python3 -c "print($(date +%s.%N) - $start)" > "out-$1/wall_time"
}
variant coarse 16 32 0.06 1e-4
variant medium 32 64 0.03 1e-4
variant medium-dt 32 64 0.03 1e-5
variant fine 64 128 0.015 1e-4
/usr/bin/python3 "$here/contrib/benchmarks/compare_dimpled.py" fine coarse medium medium-dt
