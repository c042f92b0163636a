#!/bin/bash
# Every shipped parameter file names its program on a "# program: NAME"
# line, contrib/program_of.sh finds it, and the file passes --validate of
# that program (so contrib/run.sh runs the right one for every file); a
# file without the line goes by its subsections.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
static=$1; dynamics=$2; sweep=$3; shift 3
fail() { echo "FAILED: $*"; exit 1; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
for f in "$@"; do
  grep -q "^# program: mbshell-" "$f" || fail "$f names no program"
  program=$("$here/contrib/program_of.sh" "$f")
  case $program in
    mbshell-static) "$static" --validate "$f" ;;
    mbshell-dynamics) "$dynamics" --validate "$f" ;;
    mbshell-sweep) "$sweep" --validate "$f" ;;
  esac || fail "$f is not a valid file of $program"
done
# Without the line: the subsections decide.
cd "$work"
grep -v "^# program:" "$here/prm/sweep-case-I-frequency.prm" > unnamed-sweep.prm
grep -v "^# program:" "$here/prm/static-case-I.prm" > unnamed-static.prm
grep -v "^# program:" "$here/prm/resonance-case-I-stress-free.prm" > unnamed-dynamics.prm
for p in sweep static dynamics; do
  [ "$("$here/contrib/program_of.sh" unnamed-$p.prm)" = mbshell-$p ] || fail "a file without a program line: not mbshell-$p"
done
echo "# program: mbshell-flow" > bad.prm
"$here/contrib/program_of.sh" bad.prm 2> bad.log && fail "an unknown program accepted"
grep -q "allowed: mbshell-static, mbshell-dynamics, mbshell-sweep" bad.log || fail "unknown program: $(cat bad.log)"
echo "$# files: each names its program and validates with it"
