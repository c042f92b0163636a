#!/bin/bash
# Every shipped parameter file must pass --validate.
set -eu
exe=$1; shift
for f in "$@"; do "$exe" --validate "$f"; done
