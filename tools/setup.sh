#!/usr/bin/env bash
# Installs what building and testing libfcg needs: the Debian packages that are
# missing, and the Python test dependencies in a project-local virtual
# environment (.venv). Idempotent; says nothing when everything is there.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)

debs=(build-essential cmake ninja-build pkg-config
      libeigen3-dev libccd-dev libassimp-dev liblcm-dev liblcm-bin libglib2.0-dev
      libqhull-dev libgtest-dev libbenchmark-dev abigail-tools assimp-testmodels
      python3 python3-venv iproute2 locales libc-l10n)
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Python test dependencies, pinned, in .venv.
py_reqs="$top/tests/python/requirements.txt"
venv="$top/.venv"
stamp="$venv/.requirements.stamp"
if [ ! -x "$venv/bin/python" ]; then
  echo "setup: creating $venv"
  python3 -m venv "$venv"
fi
if [ ! -f "$stamp" ] || ! cmp -s "$py_reqs" "$stamp"; then
  echo "setup: installing Python test dependencies"
  "$venv/bin/python" -m pip install -q -r "$py_reqs"
  cp "$py_reqs" "$stamp"
fi
