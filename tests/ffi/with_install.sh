#!/bin/sh
# Installs the build into a fresh temporary prefix, runs a command with
# FCG_PREFIX and FCG_LIBDIR pointing at it, and removes the prefix.
# usage: with_install.sh BUILD_DIR COMMAND [ARGS...]
set -eu
build=$1; shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
FCG_PREFIX=$tmp/prefix
FCG_LIBDIR=$(dirname "$(find "$FCG_PREFIX" -name "libfcg.so" | head -n 1)")
export FCG_PREFIX FCG_LIBDIR
"$@"
