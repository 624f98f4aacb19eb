#!/bin/sh
# check_abidiff.sh's exit-code policy on tiny libraries built here: an added
# function passes; a grown struct, a changed parameter type and a removed
# function fail. usage: abidiff_policy_test.sh CC CHECK_ABIDIFF_SH
set -u
cc=$1 check=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
cat > v1.c <<'SRC'
#include <stdint.h>
typedef struct opts { uint32_t struct_size; double mu; } opts;
int api_a(opts *o) { return (int)o->mu; }
int api_b(int x) { return x; }
SRC
sed 's/double mu; }/double mu; double extra; }/' v1.c > grown.c
sed 's/int api_b(int x)/int api_b(long x)/' v1.c > retyped.c
grep -v api_b v1.c > removed.c
{ cat v1.c; echo 'int api_c(int x) { return x + 1; }'; } > added.c
for v in v1 grown retyped removed added; do
  "$cc" -g -O0 -shared -fPIC "$v.c" -o "lib$v.so" || exit 1
done
sh "$check" --update libv1.so v1.xml >/dev/null || exit 1
failures=0
expect() {  # want(pass|fail) variant
  if sh "$check" "lib$2.so" v1.xml >"$2.log" 2>&1; then got=pass; else got=fail; fi
  if [ "$got" = "$1" ]; then echo "abidiff_policy: $2: $got, as it should"
  else echo "abidiff_policy: $2: $got, expected $1"; cat "$2.log"; failures=$((failures + 1)); fi
}
expect pass v1
expect pass added
expect fail grown
expect fail retyped
expect fail removed
[ $failures -eq 0 ]
