#!/bin/bash
# The test suite: install, build (Release unless given), run ctest.
# Usage: contrib/test.sh [Release|Debug]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
type=${1:-Release}
build="$here/build-test-$type"
"$here/contrib/setup.sh" "$build" "$type"
# mpirun refuses root unless told (CI runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
cd "$build"
ctest --output-on-failure -j2
