#!/bin/sh
# Runs a command in a network namespace of its own with multicast on loopback,
# so the LCM traffic of a test never leaves it (BRIEF: LCM only in a namespace).
# Needs root or user namespaces; fails (never skips) when neither works.
set -e
exec unshare -n -- sh -c '
  ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo || {
    echo "in_netns.sh: cannot set up loopback multicast in the namespace" >&2; exit 1; }
  exec "$@"' in_netns "$@"
