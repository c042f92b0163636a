#!/bin/bash
# Install what mbshell needs on a fresh Debian 12 machine (run as root), then
# configure and build. Usage: contrib/setup.sh [build-dir] [build-type]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
type=${2:-Release}
# libopenblas0-serial: an optimised single-threaded BLAS/LAPACK behind the
# reference libblas.so.3 (Debian's alternatives select it); the dense
# stability problems of the static study and MUMPS's fronts run 3-10x
# faster (doc/benchmarks.md). Serial, so that MPI ranks do not oversubscribe.
# paraview, python3-paraview, xvfb, xauth: contrib/render_flow.py renders a
# run off-screen (xvfb-run -a pvbatch), and a test checks it.
packages="libdeal.ii-dev openmpi-bin numdiff cmake g++ make ccache python3-matplotlib python3-numpy libopenblas0-serial libfftw3-dev paraview python3-paraview xvfb xauth"
missing=""
for p in $packages; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends $missing
fi
launcher=""
command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE="$type" $launcher
cmake --build "$build" -j2
