#!/bin/bash
# The Case I frequency sweep (prm/sweep-case-I-frequency.prm: eps = 0.8,
# 15 frequencies over 0.1-2.5 MHz, 20 periods each) on two MPI ranks, its
# results into results/ beside this file (contrib/studies/sweep_study.sh).
# Usage: studies/frequency-sweep-case-I/run.sh [WORK] | --collect WORK
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../../contrib/studies/sweep_study.sh" \
  "$here/../../prm/sweep-case-I-frequency.prm" "$here" "$@"
