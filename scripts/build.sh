#!/usr/bin/env bash
# Configures and builds polycone into build/ (or $POLYCONE_BUILD_DIR). Extra arguments go
# to CMake's configure step, e.g. scripts/build.sh -DPOLYCONE_SANITIZE=ON
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${POLYCONE_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j2
