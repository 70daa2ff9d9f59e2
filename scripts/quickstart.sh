#!/bin/bash
# Fresh machine -> a pile of a few thousand spheres poured onto a plate, as VTK for ParaView
# (out/pour/particles.pvd) and as a picture of its middle slice (out/pour/pile.png).
set -eo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install_deps.sh"
bash "$here/scripts/build.sh"
build=${REGOLITH_BUILD:-$here/build}
cd "$here"
"$build/devel/lib/regolith/regolith_pour" config/pour.yaml "$@"
if [ -f out/pour/particles.pvd ]; then
  /usr/bin/python3 scripts/plot_particles.py out/pour/particles.pvd out/pour/pile.png \
    --title "regolith_pour config/pour.yaml: the middle slice of the settled pile"
fi
