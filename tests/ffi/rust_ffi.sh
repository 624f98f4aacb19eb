#!/bin/sh
# Builds the Rust example (tests/ffi/rust, no crates, offline) against the
# installed libfcg in FCG_LIBDIR (with_install.sh), checks its #[repr(C)]
# structs against the committed layout, and checks that its dump of each mesh
# equals the C reference's, bit for bit.
# usage: rust_ffi.sh CARGO TARGET_DIR REFERENCE_DUMP STRUCT_LAYOUT PYTHON
set -eu
cargo=$1 target=$2 ref=$3 layout=$4 python=$5
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
CARGO_TARGET_DIR=$target "$cargo" build --offline --locked --release --quiet --manifest-path "$here/rust/Cargo.toml"
exe=$target/release/fcg_rust_dump
export LD_LIBRARY_PATH=$FCG_LIBDIR
ldd "$exe" | grep -q "libfcg.so.* => $FCG_LIBDIR/" || { ldd "$exe"; echo "rust_ffi: not linked to the installed libfcg" >&2; exit 1; }

LD_PRELOAD="${FCG_FFI_PRELOAD:-}" "$exe" --layout >"$tmp/layout.txt"
grep -E ' align | offset ' "$layout" | diff -u - "$tmp/layout.txt" || { echo "rust_ffi: Rust struct layout differs from $layout" >&2; exit 1; }
echo "rust_ffi: $(grep -c ' align ' "$tmp/layout.txt") #[repr(C)] structs match $layout"

cd "$tmp"
PYTHONPATH=$here "$python" -c '
from meshes import MESHES
for name, (text, mu) in sorted(MESHES.items()):
    open(name + ".obj", "w").write(text)
    print(name, mu)' >meshes.txt
while read -r name mu; do
  LD_PRELOAD="${FCG_FFI_PRELOAD:-}" "$exe" "$name.obj" "$mu" >"$name.rust"
  "$ref" "$name.obj" "$mu" >"$name.c"
  diff -u "$name.c" "$name.rust" || { echo "rust_ffi: $name: Rust answers differ from the C API's" >&2; exit 1; }
  echo "rust_ffi: $name (mu $mu): $(grep -c '^grasp ' "$name.rust") grasps, every field bit-identical to C"
done <meshes.txt
[ -s meshes.txt ]
