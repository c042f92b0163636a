#!/bin/bash
# Wall time of the full Case I static study against the resolution, and the
# located critical eps (compare with the finest for the error).
# Usage: contrib/benchmarks/static_benchmark.sh [build-dir]  (prints a table)
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
exe=${1:-$here/build}/mbshell-static
work=$(mktemp -d)
echo "| elements | wall s | eps P4 | eps P5 | limit P4 | limit north |"
echo "|---|---|---|---|---|---|"
for n in 16 24 32 48 64; do
  sed -e "s/set Number of elements = .*/set Number of elements = $n/" \
      -e "s|set Directory = .*|set Directory = $work/out-$n|" \
      "$here/prm/static-case-I.prm" > "$work/case-$n.prm"
  start=$(date +%s.%N)
  "$exe" "$work/case-$n.prm" > /dev/null
  end=$(date +%s.%N)
  c="$work/out-$n/critical-points.csv"
  p4=$(awk -F, '$1=="spherical" && $5==4 {print $3; exit}' "$c")
  p5=$(awk -F, '$1=="spherical" && $5==5 {print $3; exit}' "$c")
  l4=$(awk -F, '$1=="P4" && $2=="limit" {print $3; exit}' "$c")
  ln=$(awk -F, '$1=="dimple-north" && $2=="limit" {print $3; exit}' "$c")
  printf "| %d | %.1f | %s | %s | %s | %s |\n" $n "$(echo "$end - $start" | bc)" "$p4" "$p5" "$l4" "$ln"
done
rm -rf "$work"
