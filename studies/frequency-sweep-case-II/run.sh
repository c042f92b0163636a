#!/bin/bash
# The Case II frequency sweep (prm/sweep-case-II-frequency.prm: eps = 0.6,
# 10 frequencies over 0.3-1.5 MHz, ten periods each, no contact law) on two
# MPI ranks, its results into results/ beside this file
# (contrib/studies/sweep_study.sh).
# Usage: studies/frequency-sweep-case-II/run.sh [WORK] | --collect WORK
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../../contrib/studies/sweep_study.sh" \
  "$here/../../prm/sweep-case-II-frequency.prm" "$here" "$@"
