#!/bin/bash
# Configures and builds regolith (library, tools, nodes, tests) into ${REGOLITH_BUILD:-build}.
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH   # Debian's python3 must win over any pyenv one (catkin_pkg)
here=$(cd "$(dirname "$0")/.." && pwd)
build=${REGOLITH_BUILD:-$here/build}
jobs=${JOBS:-$(nproc)}
launcher=""; command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
cmake -S "$here" -B "$build" $launcher -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DPython3_EXECUTABLE=/usr/bin/python3 >"$build.cmake.log" 2>&1 || { cat "$build.cmake.log"; exit 1; }
cmake --build "$build" -j"$jobs"
cmake --build "$build" --target regolith_tests -j"$jobs"
