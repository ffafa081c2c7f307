#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, Clang 14 with ASan + UBSan) and runs each one for a
# bounded time, starting from the seed corpora (the tests' and examples' files) and the
# crashes found so far (fuzz/regressions/). Fails on any crash, leak, sanitizer report,
# failed check or timeout; the input that did it is left in build-fuzz/crashes/, and
# belongs in fuzz/regressions/<target>/ once fixed (CTest replays those in every build).
#
#   scripts/fuzz.sh              # 60 s per target
#   scripts/fuzz.sh 300          # 300 s per target
#   FUZZ_TARGETS="round_trip" scripts/fuzz.sh 30
#   FUZZ_PRESET=clang-sanitize scripts/fuzz.sh   # in that preset's build (what .ci/run does)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
"$root/scripts/bootstrap.sh" --clang
preset="${FUZZ_PRESET:-fuzz}"
build="$root/build-$preset"
(cd "$root" && cmake --preset "$preset" >/dev/null)
targets="${FUZZ_TARGETS:-cdd_reader scene_reader mesh_readers round_trip}"
for t in $targets; do cmake --build "$build" -j2 --target "polycone_fuzz_$t"; done

mkdir -p "$build/crashes"
summary=()
status=0
for t in $targets; do
  corpus="$build/corpus/$t"  # grows from run to run; the seeds are only read
  mkdir -p "$corpus"
  mapfile -t seeds < "$build/fuzz/$t.seeds"
  log="$build/fuzz_$t.log"
  echo "fuzz: $t for $seconds s"
  if ! "$build/fuzz/polycone_fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/crashes/$t-" \
      "$corpus" "${seeds[@]}" "$root/fuzz/regressions/$t" > "$log" 2>&1; then
    echo "fuzz: $t FAILED; the last lines of $log:" >&2
    tail -n 40 "$log" >&2
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  size=$(find "$corpus" -type f | wc -l)
  summary+=("$t: $runs executions in $seconds s, corpus $size inputs")
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $status
