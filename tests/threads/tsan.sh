#!/bin/sh
# ThreadSanitizer run of concurrent_plan: configures and builds libfcg alone
# with -fsanitize=thread in BIN_DIR (a build of its own: TSan cannot share a
# process with ASan), builds the test program against it, and runs it. Any
# data race report fails the test (halt_on_error).
# usage: tsan.sh SOURCE_DIR BIN_DIR GENERATOR CXX [THREADS ROUNDS]
set -eu
src=$1 bin=$2 gen=$3 cxx=$4 threads=${5:-6} rounds=${6:-1}
mkdir -p "$bin"
# -O1: a quicker build; the race detection does not depend on it.
cmake -S "$src" -B "$bin" -G "$gen" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
      -DFCG_SANITIZE=thread -DFCG_BUILD_TESTS=OFF -DFCG_BUILD_STATIC=OFF >"$bin/configure.log" 2>&1 \
  || { cat "$bin/configure.log"; exit 1; }
cmake --build "$bin" --target fcg -j2 >"$bin/build.log" 2>&1 || { tail -n 50 "$bin/build.log"; exit 1; }
lib=$(dirname "$(find "$bin/libfcg" -name 'libfcg.so' | head -n 1)")
"$cxx" -std=c++17 -O1 -g -fsanitize=thread -pthread -I "$src/include" -I "$src/tools/shapes" \
       "$src/tests/threads/concurrent_plan.cpp" "$src/tools/shapes/shapes.cpp" \
       -L "$lib" -lfcg -Wl,-rpath,"$lib" -o "$bin/concurrent_plan_tsan"
nm -D "$lib/libfcg.so" | grep -q __tsan_init || { echo "tsan: $lib/libfcg.so is not instrumented" >&2; exit 1; }
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$src/tests/sanitizer/tsan.supp" \
  "$bin/concurrent_plan_tsan" "$threads" "$rounds"
