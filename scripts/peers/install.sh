#!/usr/bin/env bash
# Install the peers `meshbench eval --peers` runs beside its own meshers, from Debian 12
# (bookworm) packages, and build meshbench's PCL runner. Installing packages needs root
# (apt-get); 3-5 minutes and about 2 GB of packages on a fresh machine. Packages already
# installed are not installed again (no root needed then; only the runner is rebuilt).
#
#   PCL 1.13      libpcl-dev (+ g++, pkg-config) for pcl_runner.cpp; pcl-tools
#   VTK 9.1       python3-vtk9        (vtk_runner.py)
#   Open3D 0.16   python3-open3d      (open3d_runner.py)
#
# usage: scripts/peers/install.sh [OUTPUT_DIR]   (the runner goes to OUTPUT_DIR, default
#        target/peers of the workspace, where meshbench looks for it; or set MESHBENCH_PEERS)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
packages="libpcl-dev pcl-tools g++ pkg-config python3 python3-numpy python3-vtk9 python3-open3d"
missing=""
for p in $packages; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
if [ -n "$missing" ]; then
    if [ "$(id -u)" -ne 0 ]; then
        echo "scripts/peers/install.sh: Debian packages missing:$missing; run it as root (sudo just peers)" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    # shellcheck disable=SC2086
    apt-get install -y --no-install-recommends $missing
else
    echo "Debian packages already installed: $packages"
fi
"$here/build_pcl_runner.sh" "${1:-${MESHBENCH_PEERS:-$here/../../target/peers}}"
/usr/bin/python3 -c 'import vtk, open3d; print("VTK", vtk.vtkVersion.GetVTKVersion(), "/ Open3D", open3d.__version__)'
echo "peers installed: meshbench eval ... --peers"
