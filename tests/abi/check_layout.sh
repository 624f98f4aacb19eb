#!/bin/sh
# The layout the C and the C++ build of struct_layout.c print must be exactly
# the committed struct_layout.txt, and every struct defined in a public header
# must be in it. usage: check_layout.sh LAYOUT_C LAYOUT_CXX EXPECTED INCLUDE_DIR
set -eu
c_out=$("$1")
cxx_out=$("$2")
expected=$3
inc=$4
if ! printf '%s\n' "$c_out" | diff -u "$expected" - ; then
  echo "check_layout: the C layout differs from $expected (+ is what the headers give now)" >&2
  exit 1
fi
if ! printf '%s\n' "$cxx_out" | diff -u "$expected" - ; then
  echo "check_layout: the C++ layout differs from $expected" >&2
  exit 1
fi
for s in $(sed -n 's/^typedef struct \(fcg_[a-z_0-9]*\) {.*/\1/p' "$inc"/fcg/*.h); do
  grep -q "^$s size " "$expected" || { echo "check_layout: $s is defined in a header but not in $expected" >&2; exit 1; }
done
echo "check_layout: $(grep -c ' size .* align ' "$expected") structs, $(grep -c ' offset ' "$expected") fields, as committed (C and C++)"
