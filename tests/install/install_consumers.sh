#!/usr/bin/env bash
# Installs the build into a fresh temporary prefix and uses it as a user would,
# from outside the source tree: checks the installed layout, runs the installed
# fcg-tool, and builds and runs consumer/plan_cube.c four ways: plain
# `cc $(pkg-config --cflags --libs fcg)`, `pkg-config fcg-static`, and a CMake
# project with find_package(fcg) linking fcg::fcg and fcg::fcg_static. Also
# checks that find_package(fcg 1.0) refuses this 0.x release (same-major rule).
#
# usage: install_consumers.sh BUILD_DIR SOURCE_DIR CC GENERATOR ABI VERSION
#        "SANITIZE_FLAGS" HAVE_STATIC(0|1) PROGRAMS(comma-separated, e.g. fcg-tool,fcgd)
set -euo pipefail
# No `producer | grep -q` below: grep -q stops reading at the first match, the
# producer may then die of SIGPIPE, and pipefail would call that a failure.
build=$1 src=$2 cc=$3 generator=$4 abi=$5 version=$6 san=$7 have_static=$8 programs=$9
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "install_consumers: FAIL: $*" >&2; exit 1; }
ok() { echo "install_consumers: ok: $*"; }
loads_installed_lib() {  # program: true when it resolves libfcg.so.<abi> to the prefix's
  local got
  got=$(ldd "$1" | awk -v lib="libfcg.so.$abi" '$1 == lib {print $3}')
  [ -n "$got" ] && [ "$(realpath "$got")" = "$(realpath "$L/libfcg.so.$abi")" ]
}

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
libdir=
for d in lib lib64 lib/*-linux-gnu; do
  if [ -e "$prefix/$d/libfcg.so" ]; then libdir=$d; break; fi
done
[ -n "$libdir" ] || fail "no libfcg.so under $prefix"
L=$prefix/$libdir

# Layout: every public header, the library with its SONAME and symlinks.
for h in "$src"/include/fcg/*.h; do
  cmp -s "$h" "$prefix/include/fcg/$(basename "$h")" || fail "header $(basename "$h") not installed as is"
done
src_h=("$src"/include/fcg/*.h)
inst_h=("$prefix"/include/fcg/*)
[ "${#inst_h[@]}" -eq "${#src_h[@]}" ] || fail "extra files in include/fcg"
[ "$(readlink "$L/libfcg.so")" = "libfcg.so.$abi" ] || fail "libfcg.so -> $(readlink "$L/libfcg.so")"
[ "$(readlink "$L/libfcg.so.$abi")" = "libfcg.so.$abi.0.0" ] || fail "libfcg.so.$abi -> $(readlink "$L/libfcg.so.$abi")"
dyn=$(readelf -d "$L/libfcg.so.$abi.0.0")
grep -q "SONAME.*\[libfcg.so.$abi\]" <<<"$dyn" || fail "SONAME is not libfcg.so.$abi"
if grep -qE 'RPATH|RUNPATH' <<<"$dyn"; then fail "installed libfcg.so keeps a build-tree RPATH"; fi
[ -f "$L/cmake/fcg/fcgConfig.cmake" ] && [ -f "$L/cmake/fcg/fcgConfigVersion.cmake" ] || fail "CMake package missing"
ok "headers, libfcg.so.$abi.0.0 (SONAME libfcg.so.$abi, symlinks), CMake package under $libdir"
shopt -s nullglob
src_lcm=("$src"/lcmtypes/*.lcm)
for f in "${src_lcm[@]}"; do
  cmp -s "$f" "$prefix/share/fcg/lcmtypes/$(basename "$f")" || fail "$(basename "$f") not installed"
done
nlcm=${#src_lcm[@]}
ok "$nlcm .lcm files installed"

# The installed programs run and load the installed library, not the build's.
for prog in ${programs//,/ }; do
  [ -x "$prefix/bin/$prog" ] || fail "bin/$prog not installed"
  loads_installed_lib "$prefix/bin/$prog" || { ldd "$prefix/bin/$prog"; fail "$prog does not load $L/libfcg.so.$abi"; }
done
for prog in fcg-tool fcgd; do  # --version exits before fcgd touches LCM
  case ",$programs," in *",$prog,"*) ;; *) continue ;; esac
  said=$("$prefix/bin/$prog" --version)
  grep -q "libfcg $version, ABI $abi" <<<"$said" || fail "$prog --version says $said"
done
"$prefix/bin/fcg-tool" faces --json >"$tmp/faces.json" || fail "installed fcg-tool faces"
grep -q '"face_table"' "$tmp/faces.json" || fail "fcg-tool faces printed no face table"
ok "installed programs ($programs) load $L/libfcg.so.$abi; fcg-tool (and fcgd) --version, fcg-tool faces run"

consumer=$src/tests/install/consumer
# The sanitizer build's library needs instrumented consumers (empty otherwise).
export PKG_CONFIG_PATH=$L/pkgconfig
[ "$(pkg-config --modversion fcg)" = "$version" ] || fail "pkg-config --modversion fcg"
# shellcheck disable=SC2046,SC2086
"$cc" -std=c99 -pedantic -Werror -Wall -Wextra $san "$consumer/plan_cube.c" -o "$tmp/pc_shared" \
  $(pkg-config --cflags --libs fcg) -lm || fail "cc with pkg-config fcg"
LD_LIBRARY_PATH=$L "$tmp/pc_shared" || fail "pkg-config consumer (shared)"
deps=$(ldd "$tmp/pc_shared" || true)
grep -q "libfcg.so.$abi => not found" <<<"$deps" || fail "pc_shared should need LD_LIBRARY_PATH (no hidden rpath)"
ok "cc \$(pkg-config --cflags --libs fcg): built, planned, checked"

cmake_consumer() {  # dir, extra cmake args...
  local dir=$1; shift
  cmake -S "$consumer" -B "$dir" -G "$generator" -DCMAKE_C_COMPILER="$cc" \
        -DCMAKE_C_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_PREFIX_PATH="$prefix" "$@"
}
cmake_consumer "$tmp/cm_shared" >"$tmp/cm.log" 2>&1 && cmake --build "$tmp/cm_shared" >>"$tmp/cm.log" 2>&1 \
  || { cat "$tmp/cm.log"; fail "find_package consumer (fcg::fcg) does not build"; }
"$tmp/cm_shared/plan_cube" || fail "find_package consumer (fcg::fcg)"
loads_installed_lib "$tmp/cm_shared/plan_cube" || fail "fcg::fcg consumer does not load the installed library"
ok "find_package(fcg 0.1) + fcg::fcg: built, planned, checked"

if cmake_consumer "$tmp/cm_major" -DFCG_WANT_VERSION=1.0 >"$tmp/major.log" 2>&1; then
  fail "find_package(fcg 1.0) accepted release $version"
fi
grep -q "not accepted" "$tmp/major.log" || { cat "$tmp/major.log"; fail "find_package(fcg 1.0) failed for another reason"; }
ok "find_package(fcg 1.0) refuses $version (another major)"

if [ "$have_static" = 1 ]; then
  # shellcheck disable=SC2046,SC2086
  "$cc" -std=c99 -pedantic -Werror -Wall -Wextra $san "$consumer/plan_cube.c" -o "$tmp/pc_static" \
    $(pkg-config --cflags --libs fcg-static) -lm || fail "cc with pkg-config fcg-static"
  cmake_consumer "$tmp/cm_static" -DFCG_CONSUMER_STATIC=ON >"$tmp/cms.log" 2>&1 && cmake --build "$tmp/cm_static" >>"$tmp/cms.log" 2>&1 \
    || { cat "$tmp/cms.log"; fail "find_package consumer (fcg::fcg_static) does not build"; }
  for exe in "$tmp/pc_static" "$tmp/cm_static/plan_cube"; do
    dyn=$(readelf -d "$exe")
    if grep -q 'NEEDED.*libfcg' <<<"$dyn"; then fail "$exe links libfcg.so, not libfcg.a"; fi
    "$exe" >"$tmp/static.out" || { cat "$tmp/static.out"; fail "static consumer $exe"; }
    grep -q "compiled with FCG_STATIC" "$tmp/static.out" || fail "$exe was not compiled with FCG_STATIC"
    tail -n 1 "$tmp/static.out"
  done
  ok "static: pkg-config fcg-static and fcg::fcg_static: built without libfcg.so, planned, checked"
  # fcg::fcg needs none of the static library's dependencies: a machine
  # without assimp's and qhull's CMake files (their -dev packages) still
  # finds it; asking for the static component there says what is missing.
  no_deps=(-DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON -DCMAKE_DISABLE_FIND_PACKAGE_Qhull=ON)
  cmake_consumer "$tmp/cm_nodeps" "${no_deps[@]}" >"$tmp/nodeps.log" 2>&1 && cmake --build "$tmp/cm_nodeps" >>"$tmp/nodeps.log" 2>&1 \
    || { cat "$tmp/nodeps.log"; fail "fcg::fcg consumer needs assimp's or qhull's CMake package"; }
  "$tmp/cm_nodeps/plan_cube" || fail "fcg::fcg consumer without the static dependencies"
  # There fcg::fcg_static is not defined (linking it would fail at generate
  # time, for want of assimp::assimp); where they are, it is, also unasked.
  grep -q "fcg_consumer: fcg::fcg_static is not defined" "$tmp/nodeps.log" \
    || { cat "$tmp/nodeps.log"; fail "fcg::fcg_static is defined without its dependencies"; }
  grep -q "fcg_consumer: fcg::fcg_static is defined" "$tmp/cm.log" \
    || { cat "$tmp/cm.log"; fail "fcg::fcg_static is not defined where its dependencies are"; }
  if cmake_consumer "$tmp/cm_nodeps_static" -DFCG_CONSUMER_STATIC=ON "${no_deps[@]}" >"$tmp/nds.log" 2>&1; then
    fail "find_package(fcg COMPONENTS static) accepted a machine without assimp's CMake package"
  fi
  grep -q "fcg::fcg_static needs the CMake packages of assimp, Qhull" "$tmp/nds.log" \
    || { cat "$tmp/nds.log"; fail "find_package(fcg COMPONENTS static) failed without naming what is missing"; }
  ok "fcg::fcg found without assimp's and qhull's CMake packages (fcg::fcg_static then undefined); COMPONENTS static names them"
fi
echo "install_consumers: all checks passed"
