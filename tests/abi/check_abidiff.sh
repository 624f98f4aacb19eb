#!/bin/sh
# Compares the ABI of a built libfcg.so with the committed baseline
# (libfcg.abi.xml, made by abidw from the headers' exported interfaces).
#   check_abidiff.sh LIB BASELINE [HEADERS_DIR]           check
#   check_abidiff.sh --update LIB BASELINE [HEADERS_DIR]  rewrite the baseline
# abidiff's exit code is a bit mask: 1 error, 2 usage, 4 "ABI changed", 8
# "incompatible change" (a function or variable removed). Bit 4 alone also
# covers real breaks (a struct's size, a parameter's type), so every bit-4
# change fails too, unless it is only added functions or variables: a run with
# --no-added-syms must then come back clean. A deliberate change (a field
# appended to an options struct) needs the baseline updated in the same commit
# (docs/ABI.md).
set -u
update=0
if [ "${1:-}" = "--update" ]; then update=1; shift; fi
lib=$1 baseline=$2 headers=${3:-}
set -- --exported-interfaces-only --no-corpus-path --no-comp-dir-path --no-show-locs --type-id-style hash
[ -n "$headers" ] && set -- "$@" --headers-dir "$headers" --drop-private-types
if [ $update = 1 ]; then
  abidw "$@" --out-file "$baseline" "$lib" || exit 1
  echo "check_abidiff: wrote $baseline from $lib"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
abidw "$@" --out-file "$tmp/current.xml" "$lib" || { echo "check_abidiff: abidw failed on $lib" >&2; exit 1; }
abidiff "$baseline" "$tmp/current.xml" >"$tmp/report" 2>&1
rc=$?
if [ $rc -eq 0 ]; then
  echo "check_abidiff: $lib has the baseline's ABI ($(grep -c '<elf-symbol ' "$baseline") symbols)"
  exit 0
fi
cat "$tmp/report"
if [ $((rc & 3)) -ne 0 ]; then
  echo "check_abidiff: abidiff failed to run (exit $rc)" >&2; exit 1
fi
if [ $((rc & 8)) -ne 0 ]; then
  echo "check_abidiff: INCOMPATIBLE ABI change against $baseline (exit $rc): a new SONAME is needed, see docs/ABI.md" >&2; exit 1
fi
abidiff --no-added-syms "$baseline" "$tmp/current.xml" >"$tmp/report2" 2>&1
rc2=$?
if [ $rc2 -ne 0 ]; then
  cat "$tmp/report2"
  echo "check_abidiff: an existing interface changed (abidiff exit $rc2, 4 = changed, compatible or not); if it is an allowed change (docs/ABI.md) update the baseline" >&2
  exit 1
fi
echo "check_abidiff: only additions against $baseline (allowed in a minor release; update the baseline with --update)"
exit 0
