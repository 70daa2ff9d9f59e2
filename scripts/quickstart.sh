#!/bin/bash
# Fresh machine -> a pile of a few thousand spheres poured onto a plate, as VTK for ParaView.
set -eo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install_deps.sh"
bash "$here/scripts/build.sh"
build=${REGOLITH_BUILD:-$here/build}
cd "$here"
"$build/devel/lib/regolith/regolith_pour" config/pour.yaml "$@"
