#!/bin/bash
# The main job: install, build, run a study and plot it. A dynamics-*.prm file
# runs mbshell-dynamics (time series plot), any other mbshell-static
# (bifurcation diagram). Usage: contrib/run.sh [file.prm]
# (default: the dimpled Case I bubble at 0.5 MHz, two periods).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prm=$(realpath "${1:-$here/prm/dynamics-case-I-0.5MHz-short.prm}")
"$here/contrib/setup.sh" "$here/build" Release
case "$(basename "$prm")" in
  dynamics-*) program=mbshell-dynamics; plot=plot_dynamics.py ;;
  *) program=mbshell-static; plot=plot_bifurcation.py ;;
esac
"$here/build/$program" --validate "$prm"
cd "$(dirname "$prm")/.."
"$here/build/$program" "$prm"
dir=$(sed -n 's/^ *set Directory *= *//p' "$prm" | tail -1)
/usr/bin/python3 "$here/contrib/$plot" "$dir"
