#!/bin/bash
# numdiff as deal.II's run_test.sh calls it (numdiff -a A -r R -s SEP
# golden output), but with the tolerances that the golden file states on its
# first line, "numdiff tolerance: relative R absolute A" (tests/tests.h,
# golden_output). A golden .output without that line is an error: every test
# says how close its numbers must be. Other calls (deal.II's configure-time
# checks of numdiff) pass through unchanged.
set -u
numdiff=${MBSHELL_NUMDIFF:-/usr/bin/numdiff}
args=("$@")
n=${#args[@]}
if [ "$n" -lt 2 ]; then exec "$numdiff" "$@"; fi
golden=${args[$((n - 2))]}
case "$golden" in
  *.output | *.output.*) ;;
  *) exec "$numdiff" "$@" ;;
esac
read -r first < "$golden"
if [[ ! "$first" =~ ^numdiff\ tolerance:\ relative\ ([^ ]+)\ absolute\ ([^ ]+)$ ]]; then
  echo "$golden: the first line must be 'numdiff tolerance: relative R absolute A'"
  exit 2
fi
relative=${BASH_REMATCH[1]}
absolute=${BASH_REMATCH[2]}
for ((i = 0; i < n - 1; ++i)); do
  case "${args[$i]}" in
    -a) args[$((i + 1))]=$absolute ;;
    -r) args[$((i + 1))]=$relative ;;
  esac
done
exec "$numdiff" "${args[@]}"
