#!/bin/bash
# contrib/render_flow.py under xvfb-run -a pvbatch, on a one-period coupled
# run of the short dimpled prm on a coarse mesh: it writes
# flow-compression.png and flow-expansion.png, at the instants of
# extremes.csv, and neither is blank (many colours, and pixels that differ).
set -u
. "$(dirname "$0")/coarse_coupled.sh"
exe=$1; prm=$2; script=$3; dir=$4
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
command -v pvbatch > /dev/null || fail "no pvbatch (contrib/setup.sh installs paraview)"
command -v xvfb-run > /dev/null || fail "no xvfb-run (contrib/setup.sh installs xvfb)"
{ cat "$prm"
  coarse_coupled_settings
  printf 'subsection Forcing\n  set Duration in periods = 1\nend\n'
  printf 'subsection Output\n  set Directory = run\n  set Interval in periods = 0.1\n  set Test mode = true\nend\n'
} > run.prm
"$exe" run.prm > run.log 2>&1 || { cat run.log; fail "the run"; }
[ "$(grep -c ',dynamic,' run/extremes.csv)" -eq 2 ] || fail "extremes.csv: $(cat run/extremes.csv)"
xvfb-run -a pvbatch "$script" run > render.log 2>&1
status=$?
# The virtual X server, not the script, failed now and then on a loaded
# machine ("bad X server connection"): once more, on a server number of
# its own (the log of the first try is kept).
if grep -q "bad X server connection" render.log; then
  mv render.log render-first-try.log
  xvfb-run -n $((200 + $$ % 100)) pvbatch "$script" run > render.log 2>&1
  status=$?
fi
grep -q "wrote run/flow-expansion.png" render.log || { cat render.log; fail "pvbatch exit $status"; }
/usr/bin/python3 - <<'PY' || fail "blank images"
import sys
import matplotlib.image as image
import numpy as np
ok = True
for kind in ("compression", "expansion"):
    png = image.imread("run/flow-%s.png" % kind)
    rgb = (png[:, :, :3] * 255).astype(int)
    colours = len(np.unique(rgb.reshape(-1, 3), axis=0))
    spread = float(rgb.std())
    good = png.shape[0] >= 600 and colours > 100 and spread > 10
    print(kind, png.shape, colours, "colours, spread", round(spread, 1), "OK" if good else "BLANK")
    ok = ok and good
sys.exit(0 if ok else 1)
PY
