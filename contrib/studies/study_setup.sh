# Sourced by the studies' run.sh scripts (after `set -euo pipefail` and
# here=<the study's folder>): root, the repository; work, $1 or a new
# temporary folder (created); mbshell built in build/ if needed.
root=$(cd "$here/../.." && pwd)
work=${1:-$(mktemp -d)}
"$root/contrib/setup.sh" "$root/build" Release > /dev/null
mkdir -p "$work"
