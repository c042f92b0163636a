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
command -v Xvfb > /dev/null || fail "no Xvfb (contrib/setup.sh installs xvfb)"
{ cat "$prm"
  coarse_coupled_settings
  printf 'subsection Forcing\n  set Duration in periods = 1\nend\n'
  printf 'subsection Output\n  set Directory = run\n  set Interval in periods = 0.1\n  set Test mode = true\nend\n'
} > run.prm
"$exe" run.prm > run.log 2>&1 || { cat run.log; fail "the run"; }
[ "$(grep -c ',dynamic,' run/extremes.csv)" -eq 2 ] || fail "extremes.csv: $(cat run/extremes.csv)"
# The virtual X server is started here, and pvbatch runs once its socket
# exists (a client that connects then waits for the server). xvfb-run -a
# handed pvbatch a display that refused it now and then on a loaded machine
# ("bad X server connection"), twice in a row once; up to three servers,
# each on a free display number, are tried (the logs of failed tries are
# kept).
render() { # display number
  local n=$1 xpid status
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp > "xvfb-$n.log" 2>&1 &
  xpid=$!
  for _ in $(seq 200); do
    [ -S "/tmp/.X11-unix/X$n" ] && break
    kill -0 "$xpid" 2> /dev/null || return 1
    sleep 0.1
  done
  DISPLAY=":$n" pvbatch "$script" run > render.log 2>&1
  status=$?
  kill "$xpid" 2> /dev/null
  wait "$xpid" 2> /dev/null
  return $status
}
status=1
for try in 1 2 3; do
  n=$((100 + ($$ + 97 * try) % 800))
  while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do n=$((n + 1)); done
  render "$n"
  status=$?
  grep -q "wrote run/flow-expansion.png" render.log && break
  [ -f render.log ] && mv render.log "render-try-$try.log"
done
grep -q "wrote run/flow-expansion.png" render.log 2> /dev/null ||
  { tail -5 render-try-*.log xvfb-*.log; fail "pvbatch exit $status in three tries"; }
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
