#!/bin/bash
# The test suite: install, build (Release unless given), run ctest.
# Usage: contrib/test.sh [Release|Debug]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
type=${1:-Release}
build="$here/build-test-$type"
"$here/contrib/setup.sh" "$build" "$type"
cd "$build"
ctest --output-on-failure -j2
