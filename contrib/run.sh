#!/bin/bash
# The main job: install, build, run a study and plot it. The program is the
# one the file names (contrib/program_of.sh); the plot: the bifurcation
# diagram of a static study, the time series of a dynamic run, the speed
# figures of a sweep. Usage: contrib/run.sh [file.prm]
# (default: the dimpled Case I bubble at 0.5 MHz, two periods).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prm=$(realpath "${1:-$here/prm/dynamics-case-I-0.5MHz-short.prm}")
"$here/contrib/setup.sh" "$here/build" Release
program=$("$here/contrib/program_of.sh" "$prm")
case $program in
  mbshell-static) plot=plot_bifurcation.py ;;
  mbshell-dynamics) plot=plot_dynamics.py ;;
  mbshell-sweep) plot=plot_sweep.py ;;
esac
"$here/build/$program" --validate "$prm"
cd "$(dirname "$prm")/.."
"$here/build/$program" "$prm"
dir=$(sed -n 's/^ *set Directory *= *//p' "$prm" | tail -1)
/usr/bin/python3 "$here/contrib/$plot" "$dir"
