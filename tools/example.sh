#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run fcg-tool on the
# built-in example object. Extra arguments go to fcg-tool (default: faces).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/tools/setup.sh"
cmake -S "$top" -B "$top/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$top/build" --target fcg-tool -j"$(nproc)" >/dev/null
if [ $# -eq 0 ]; then set -- faces; fi
exec "$top/build/tools/fcg-tool/fcg-tool" "$@"
