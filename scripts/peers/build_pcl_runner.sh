#!/usr/bin/env bash
# Build meshbench's PCL runner (scripts/peers/pcl_runner.cpp) against Debian's libpcl-dev.
# usage: scripts/peers/build_pcl_runner.sh [OUTPUT_DIR]   (default: target/peers of the workspace)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$(realpath -m "${1:-${MESHBENCH_PEERS:-$here/../../target/peers}}")"
mkdir -p "$out"
modules="pcl_common pcl_features pcl_search pcl_kdtree pcl_surface"
if ! cflags="$(pkg-config --cflags $modules 2>/dev/null)"; then
    echo "pkg-config cannot find PCL ($modules): install libpcl-dev (scripts/peers/install.sh)" >&2
    exit 1
fi
libs="$(pkg-config --libs $modules)"
# PCL's headers pull in FLANN's and Boost's; the libraries below are what they link against.
g++ -O2 -DNDEBUG -std=c++17 -fopenmp $cflags "$here/pcl_runner.cpp" -o "$out/pcl_runner.partial" \
    $libs -lflann_cpp -llz4 -fopenmp
mv "$out/pcl_runner.partial" "$out/pcl_runner"
echo "built $out/pcl_runner ($("$out/pcl_runner" --version))"
