#!/bin/bash
# Fresh machine -> the whole test suite (unit, physics, ROS). Exits non-zero on any failure.
set -eo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install_deps.sh"
bash "$here/scripts/build.sh"
build=${REGOLITH_BUILD:-$here/build}
export ROS_HOME=$(mktemp -d)
cd "$build"
# Tests labelled "long" (minutes of CPU each) are left out: `ctest -L long` runs them.
ctest --output-on-failure -j"${JOBS:-2}" --timeout 900 -LE long
