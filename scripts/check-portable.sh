#!/usr/bin/env bash
# Compiles every source of the library and the CLI for aarch64 (Jetson, Apple silicon,
# Graviton) without linking: clang -fsyntax-only against Debian's aarch64 cross headers
# (libc6-dev-arm64-cross, libstdc++-12-dev-arm64-cross), with warnings as errors. The x86
# fast paths are then absent because the target is not x86. GMP's gmp.h is taken from the
# host (Debian ships no arm64 GMP without multiarch; the header is the same for 64-bit
# Linux targets). The portable path itself is built and tested on x86 by the clang preset
# (POLYCONE_PORTABLE=ON, the whole test suite).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
clang=$(command -v clang++-14 || command -v clang++ || true)
[ -n "$clang" ] || { echo "check-portable: no clang++ (scripts/bootstrap.sh --clang)" >&2; exit 1; }
[ -d /usr/aarch64-linux-gnu/include/c++ ] || {
  echo "check-portable: no aarch64 cross headers (scripts/bootstrap.sh --clang)" >&2; exit 1; }
cd "$root"
shim=$(mktemp -d)
trap 'rm -rf "$shim"' EXIT
cp "/usr/include/$(gcc -print-multiarch)/gmp.h" "$shim/"
mapfile -t files < <(git ls-files 'src/*.cpp' 'apps/*.cpp')
printf '%s\n' "${files[@]}" | xargs -P 2 -I{} "$clang" --target=aarch64-linux-gnu -std=c++20 \
  -fsyntax-only -Wall -Wextra -Werror -DPOLYCONE_VERSION='"0"' -I include -I src \
  -isystem "$shim" {}
echo "check-portable: ${#files[@]} files of src/ and apps/ compile for aarch64-linux-gnu"
