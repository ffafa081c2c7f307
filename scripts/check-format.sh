#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted as .clang-format says (clang-format 14).
#   scripts/check-format.sh        # check
#   scripts/check-format.sh --fix  # rewrite the files in place
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
format=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$format" ] || { echo "check-format: no clang-format (scripts/bootstrap.sh --clang)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${1:-}" = "--fix" ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
if ! "$format" --dry-run --Werror "${files[@]}" 2> /tmp/polycone-format.$$; then
  grep -o '^[^:]*\.\(cpp\|hpp\|h\|cc\)' /tmp/polycone-format.$$ | sort -u | sed 's/^/  not formatted: /' >&2
  rm -f /tmp/polycone-format.$$
  echo "check-format: run scripts/check-format.sh --fix" >&2
  exit 1
fi
rm -f /tmp/polycone-format.$$
echo "check-format: ${#files[@]} files formatted"
