#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and plan grasps on the
# built-in example object (a 26-face rhombicuboctahedron, mu = 0.25, every
# one of its 14,950 face sets examined). Extra arguments go to fcg-tool
# instead (e.g. `faces`, or `grasp --json`).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/tools/setup.sh"
cmake -S "$top" -B "$top/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$top/build" --target fcg-tool -j"$(nproc)" >/dev/null
if [ $# -eq 0 ]; then set -- grasp; fi
exec "$top/build/tools/fcg-tool/fcg-tool" "$@"
