#!/bin/sh
# The symbols libfcg.so exports must be exactly the committed list: nothing
# internal leaks, nothing public disappears. Update the list on purpose only.
set -eu
lib=$1
expected=$2
actual=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sed 's/@.*//' | sort -u)
if ! printf '%s\n' "$actual" | diff -u "$expected" - ; then
  echo "check_exports: $lib exports differ from $expected (lines with + are new, - are missing)" >&2
  exit 1
fi
echo "check_exports: $(printf '%s\n' "$actual" | wc -l) symbols, all as committed"
soname=$(readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
echo "check_exports: SONAME $soname"
