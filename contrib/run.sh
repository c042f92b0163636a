#!/bin/bash
# The main job: install, build, run mbshell-static on a parameter file
# (default: the Case I bifurcation study) and draw its bifurcation diagram.
# Usage: contrib/run.sh [file.prm]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
prm=$(realpath "${1:-$here/prm/static-case-I.prm}")
"$here/contrib/setup.sh" "$here/build" Release
"$here/build/mbshell-static" --validate "$prm"
cd "$(dirname "$prm")/.."
"$here/build/mbshell-static" "$prm"
dir=$(sed -n 's/^ *set Directory *= *//p' "$prm" | tail -1)
/usr/bin/python3 "$here/contrib/plot_bifurcation.py" "$dir"
