#!/usr/bin/env bash
# clang-tidy 14 (the checks of .clang-tidy, every warning an error) on the library and the
# CLI: every .cpp under src/ and apps/, with the compile commands of a build (default
# build-clang-sanitize, the preset .ci/run builds; the clang presets export them).
#   scripts/check-tidy.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-clang-sanitize}"
[ -f "$build/compile_commands.json" ] || {
  echo "check-tidy: no $build/compile_commands.json (cmake --preset clang-sanitize)" >&2; exit 1; }
tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
[ -n "$tidy" ] || { echo "check-tidy: no clang-tidy (scripts/bootstrap.sh --clang)" >&2; exit 1; }
cd "$root"
mapfile -t files < <(git ls-files 'src/*.cpp' 'apps/*.cpp')
log="$build/clang-tidy.log"
if ! printf '%s\n' "${files[@]}" |
    xargs -P 2 -n 4 "$tidy" -p "$build" --quiet --warnings-as-errors='*' > "$log" 2>&1; then
  grep -E "(warning|error):" "$log" | sort -u | head -50 >&2
  echo "check-tidy: failed; the whole log is $log" >&2
  exit 1
fi
echo "check-tidy: ${#files[@]} files of src/ and apps/, no finding"
