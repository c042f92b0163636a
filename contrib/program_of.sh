#!/bin/bash
# The program a parameter file is for: the name on its "# program: NAME"
# line (every file in prm/ has one), else what its subsections say (a Sweep
# subsection: mbshell-sweep; Study or Continuation: mbshell-static; else
# mbshell-dynamics). Usage: contrib/program_of.sh FILE.prm
set -eu
file=$1
[ -r "$file" ] || { echo "program_of.sh: cannot read $file" >&2; exit 1; }
named=$(sed -n 's/^# *program: *\([a-z-]*\).*/\1/p' "$file" | head -1)
if [ -n "$named" ]; then
  case "$named" in
    mbshell-static|mbshell-dynamics|mbshell-sweep) echo "$named"; exit 0 ;;
    *) echo "program_of.sh: $file names the program '$named'; allowed: mbshell-static, mbshell-dynamics, mbshell-sweep" >&2; exit 1 ;;
  esac
fi
if grep -q "^ *subsection  *Sweep" "$file"; then echo mbshell-sweep
elif grep -q "^ *subsection  *\(Study\|Continuation\)" "$file"; then echo mbshell-static
else echo mbshell-dynamics
fi
