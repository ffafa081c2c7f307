#!/usr/bin/env bash
# clang-tidy (the checks of .clang-tidy, warnings as errors) on the library and the CLI:
# every .cpp under src/ and apps/, with the compile commands of a build (default
# build-clang, the clang preset, which exports them).
#   scripts/check-tidy.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-clang}"
[ -f "$build/compile_commands.json" ] || { echo "check-tidy: no $build/compile_commands.json (cmake --preset clang)" >&2; exit 1; }
tidy=$(command -v run-clang-tidy-14 || command -v run-clang-tidy || true)
[ -n "$tidy" ] || { echo "check-tidy: no run-clang-tidy (scripts/bootstrap.sh --clang)" >&2; exit 1; }
binary=$(command -v clang-tidy-14 || command -v clang-tidy)
cd "$root"
"$tidy" -clang-tidy-binary "$binary" -p "$build" -j 2 -quiet -warnings-as-errors='*' \
  "$root/src/.*\.cpp" "$root/apps/.*\.cpp" > "$build/clang-tidy.log" 2>&1 || {
  grep -E "(warning|error):" "$build/clang-tidy.log" | sort -u | head -50 >&2
  echo "check-tidy: failed; the whole log is $build/clang-tidy.log" >&2
  exit 1
}
echo "check-tidy: $(grep -c '"file"' "$build/compile_commands.json") compile commands, src/ and apps/ clean"
