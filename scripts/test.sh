#!/usr/bin/env bash
# One command from a fresh Debian machine to a passing test suite: installs what is
# missing, builds everything with warnings as errors, and runs every test with CTest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/bootstrap.sh"
"$root/scripts/build.sh" -DPOLYCONE_WERROR=ON -DPOLYCONE_BUILD_TESTS=ON
build="${POLYCONE_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" --output-on-failure -j2
