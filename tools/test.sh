#!/usr/bin/env bash
# Quick start 2: install what is missing, build, and run every test with CTest,
# twice: the normal build, and an ASan/UBSan build of the whole suite.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/tools/setup.sh" || exit 1
jobs=$(nproc)

passed=0
failed=0
status=0
run_suite() {  # name build-dir cmake-args...
    local name=$1 dir=$2
    shift 2
    echo "== $name: configure and build ($dir)"
    cmake -S "$top" -B "$dir" -G Ninja "$@" >"$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; status=1; return; }
    cmake --build "$dir" -j"$jobs" || { status=1; return; }
    echo "== $name: ctest"
    local log="$dir/ctest-summary.log"
    ctest --test-dir "$dir" --output-on-failure -j"$jobs" 2>&1 | tee "$log"
    [ "${PIPESTATUS[0]}" -eq 0 ] || status=1
    # "N% tests passed, F tests failed out of T"
    local line f t
    line=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1)
    f=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")
    t=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\2/' <<<"$line")
    if [ -n "$line" ]; then
        passed=$((passed + t - f))
        failed=$((failed + f))
    else
        status=1
    fi
}

mkdir -p "$top/build" "$top/build-asan"
run_suite "release" "$top/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
# Sanitizers: any report aborts the process, so a test that triggers one fails.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$top/tests/sanitizer/lsan.supp:print_suppressions=0}
run_suite "asan+ubsan" "$top/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFCG_SANITIZE=address,undefined

echo
echo "both suites: $passed passed, $failed failed"
exit $status
