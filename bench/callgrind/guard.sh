#!/usr/bin/env bash
# Performance regression guard by instruction count (not by time): runs `polycone convert`
# under callgrind on the fixed inputs in bench/callgrind/inputs/, counts the instructions
# (Ir) executed inside the conversion call, and compares them with bench/callgrind/baseline.tsv.
# A separate step, run by hand or in CI: not part of ctest nor of .ci/run.
#
#   bench/callgrind/guard.sh [--binary PATH] [--update] [--tolerance PCT]
#
#   --binary PATH     the polycone CLI to measure (default: build/polycone under the repo root)
#   --update          record the counts as the new baseline.tsv (with the git commit)
#   --tolerance PCT   fail when an input's count exceeds its baseline by more than PCT percent
#                     (default 20)
#
# Exit codes: 0 every input within tolerance (or baseline updated), 1 some input regressed,
# 2 cannot measure (valgrind or binary missing, no baseline, a run failed, nothing collected).
#
# What is counted: only the instructions executed inside ONE toggled function per run,
# `polycone::to_span_form(...)` for an H-representation input and `polycone::to_face_form(...)`
# for a V-representation input, including everything they call. Never both at once:
# callgrind's --toggle-collect flips collection on entry and again on exit of each matching
# function, so nested toggles cancel. to_face_form calls to_span_form, and with both toggled
# the inner to_span_form would switch collection off and only to_face_form's own wrapper
# work would be counted. See bench/callgrind/README.md.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
inputs_dir="$here/inputs"
baseline="$here/baseline.tsv"

binary="$root/build/polycone"
update=0
tolerance=20

usage() { sed -n '7,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "guard: $*" >&2; exit 2; }

while [ $# -gt 0 ]; do
  case "$1" in
    --binary) [ $# -ge 2 ] || die "--binary needs a PATH"; binary="$2"; shift 2 ;;
    --binary=*) binary="${1#--binary=}"; shift ;;
    --update) update=1; shift ;;
    --tolerance) [ $# -ge 2 ] || die "--tolerance needs a PCT"; tolerance="$2"; shift 2 ;;
    --tolerance=*) tolerance="${1#--tolerance=}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument: $1" ;;
  esac
done

[[ "$tolerance" =~ ^-?[0-9]+([.][0-9]+)?$ ]] || die "--tolerance must be a number (percent), got '$tolerance'"

command -v valgrind >/dev/null 2>&1 ||
  die "valgrind not found. install valgrind: sudo apt-get install valgrind, or scripts/bootstrap.sh --callgrind"
{ [ -f "$binary" ] && [ -x "$binary" ]; } ||
  die "binary not found or not executable: $binary (build it: cmake --build build --target polycone_cli, or pass --binary PATH)"
binary="$(cd "$(dirname "$binary")" && pwd)/$(basename "$binary")"

shopt -s nullglob
files=("$inputs_dir"/*.ine "$inputs_dir"/*.ext)
shopt -u nullglob
[ ${#files[@]} -gt 0 ] || die "no inputs in $inputs_dir"
mapfile -t files < <(printf '%s\n' "${files[@]}" | LC_ALL=C sort)

# The build type, when the binary sits in a CMake build dir; recorded with the baseline
# because counts of a Debug and a Release build are not comparable.
build_type="unknown"
if [ -f "$(dirname "$binary")/CMakeCache.txt" ]; then
  build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$(dirname "$binary")/CMakeCache.txt")"
  build_type="${build_type:-none}"
fi

# Baseline: "input<TAB>instructions" rows; '#' lines and the "input" header row are skipped.
declare -A base=()
base_build_type=""
if [ -f "$baseline" ]; then
  while IFS=$'\t' read -r name count _; do
    case "$name" in
      "# build-type "*) base_build_type="${name#\# build-type }"; continue ;;
      \#*|""|input) continue ;;
    esac
    [[ "$count" =~ ^[0-9]+$ ]] || die "$baseline: bad count for '$name': '$count'"
    base["$name"]="$count"
  done < "$baseline"
elif [ "$update" -eq 0 ]; then
  die "no baseline at $baseline; record one with: bench/callgrind/guard.sh --update"
fi
if [ "$update" -eq 0 ] && [ -n "$base_build_type" ] && [ "$base_build_type" != "$build_type" ]; then
  echo "guard: warning: baseline recorded with build type '$base_build_type', binary is '$build_type';" \
       "counts may not be comparable" >&2
fi

tmp="$(mktemp -d "${TMPDIR:-/tmp}/polycone-callgrind.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

# Ir inside the conversion call for one input file.
measure() {
  local file="$1" base_name out log fn count
  base_name="$(basename "$file")"
  out="$tmp/$base_name.cg"
  log="$tmp/$base_name.log"
  # cdd: V-representation is a span form (-> to_face_form); otherwise (H-representation,
  # also cdd's default when the keyword is absent) a face form (-> to_span_form).
  if grep -q -m1 '^[[:space:]]*V-representation' "$file"; then fn="polycone::to_face_form"
  else fn="polycone::to_span_form"; fi
  # "(*)" matches the demangled name with its parameter list only: not the
  # "... [clone .cold]" part GCC splits off, nor to_span_form_float.
  if ! valgrind --tool=callgrind --callgrind-out-file="$out" --dump-instr=no \
        --toggle-collect="$fn(*)" \
        "$binary" convert "$file" -o /dev/null >"$log" 2>&1; then
    cat "$log" >&2
    die "run failed: valgrind --tool=callgrind $binary convert $file"
  fi
  count="$(awk '/^totals:/ {print $2; found=1; exit} /^summary:/ {s=$2} END {if (!found && s != "") print s}' "$out")"
  [[ "$count" =~ ^[0-9]+$ ]] || die "no totals:/summary: line in callgrind output for $file"
  [ "$count" -gt 0 ] || die "0 instructions collected for $base_name: --toggle-collect='$fn(*)'" \
    "matched no call (function renamed or inlined into its caller, or binary without symbols?)"
  echo "$count"
}

declare -A now=()
for f in "${files[@]}"; do
  count="$(measure "$f")"  # a plain assignment, so that set -e stops on measure's exit 2
  now["$(basename "$f")"]="$count"
done

limit="$(awk -v t="$tolerance" 'BEGIN {printf "%.6g", 1 + t / 100}')"
fail=0
printf '%-24s %14s %14s %8s  %s\n' input baseline now ratio verdict
for f in "${files[@]}"; do
  name="$(basename "$f")"
  n="${now[$name]}"
  b="${base[$name]:-}"
  if [ -z "$b" ]; then
    printf '%-24s %14s %14s %8s  %s\n' "$name" - "$n" - "new (no baseline)"
    continue
  fi
  ratio="$(awk -v n="$n" -v b="$b" 'BEGIN {printf "%.3f", n / b}')"
  verdict="$(awk -v n="$n" -v b="$b" -v l="$limit" -v t="$tolerance" 'BEGIN {
    r = n / b
    if (r > l) print "FAIL (ratio > " l ")"
    else if (r < 2 - l && t >= 0) print "ok (better: consider --update)"
    else print "ok" }')"
  [[ "$verdict" == FAIL* ]] && fail=1
  printf '%-24s %14s %14s %8s  %s\n' "$name" "$b" "$n" "$ratio" "$verdict"
done
for name in "${!base[@]}"; do
  [ -n "${now[$name]:-}" ] || echo "guard: note: baseline input '$name' is no longer in $inputs_dir" >&2
done

if [ "$update" -eq 1 ]; then
  commit="$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)"
  {
    echo "# callgrind Ir inside polycone::to_span_form / to_face_form, by bench/callgrind/guard.sh --update"
    echo "# commit $commit"
    if [ -n "$(git -C "$root" status --porcelain -- src include apps 2>/dev/null)" ]; then
      echo "# (uncommitted changes under src/ include/ apps/ when recorded)"
    fi
    echo "# build-type $build_type"
    echo "# $(valgrind --version)"
    printf 'input\tinstructions\n'
    for f in "${files[@]}"; do
      name="$(basename "$f")"
      printf '%s\t%s\n' "$name" "${now[$name]}"
    done
  } > "$baseline.tmp"
  mv "$baseline.tmp" "$baseline"
  echo "guard: baseline written to ${baseline#"$root"/} (commit $commit)"
  exit 0
fi

if [ "$fail" -ne 0 ]; then
  echo "guard: FAIL: an instruction count is above ${limit} x its baseline (tolerance ${tolerance}%);" \
       "if the change is intended, re-record with bench/callgrind/guard.sh --update" >&2
  exit 1
fi
echo "guard: ok: every instruction count is at most ${limit} x its baseline (tolerance ${tolerance}%)"
