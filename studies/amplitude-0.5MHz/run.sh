#!/bin/bash
# The Case I amplitude study at 0.5 MHz (prm/sweep-case-I-amplitude-0.5MHz.prm:
# eps = 0.5, 0.8, 1.2, ten periods each) on two MPI ranks, its results into
# results/ beside this file (contrib/studies/sweep_study.sh).
# Usage: studies/amplitude-0.5MHz/run.sh [WORK] | --collect WORK
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../../contrib/studies/sweep_study.sh" \
  "$here/../../prm/sweep-case-I-amplitude-0.5MHz.prm" "$here" "$@"
