#!/usr/bin/env bash
# Peak memory (maximum resident set size) of polycone's conversion against PPL's, on the
# yardstick's largest instances: each tool runs as its own process on the same file, in its
# benchmark mode (the yardstick's protocol: the conversion repeated for 0.3 s), and GNU time
# reports the process's peak RSS. Records; never fails on the numbers.
#
#   bench/memory/peak_memory.sh YARD_DIR [POLYCONE_BINARY]
#
# YARD_DIR is a built copy of ../shared/bench (bin_ppl made, instances/ generated; see
# bench/RESULTS.md). Needs GNU time (Debian package `time`).
set -euo pipefail
yard=${1:?usage: peak_memory.sh YARD_DIR [POLYCONE_BINARY]}
root=$(cd "$(dirname "$0")/../.." && pwd)
pc=${2:-$root/build/polycone}
[[ -x /usr/bin/time ]] || { echo "peak_memory.sh: needs GNU time: sudo apt-get install time" >&2; exit 2; }
[[ -x $yard/bin_ppl ]] || { echo "peak_memory.sh: $yard/bin_ppl missing: build the yardstick first (make -C $yard)" >&2; exit 2; }
[[ -x $pc ]] || { echo "peak_memory.sh: $pc missing: build polycone first (scripts/build.sh)" >&2; exit 2; }
files="cube_d12.ine cube_d12.ext cross_d12.ine cross_d12.ext cyclic_d4_n048.ine cyclic_d4_n100.ext
cyclic_d6_n020.ine cyclic_d6_n032.ext cyclic_d8_n020.ext randsph_d6_m200.ine randhs_d6_m200.ine
cwc_box_k48_e8.ext cwc_box_k48_e8.ine cwc_2feet_e8.ine"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
peak() { /usr/bin/time -o "$out" -f %M "$@" >/dev/null 2>&1; tail -1 "$out"; }
# the processes' start-up footprint (libraries, a tiny conversion): subtracted in the last
# columns, which compare what the conversions themselves hold
p0=$(peak "$pc" convert "$yard/instances/cube_d03.ine" --benchmark)
q0=$(peak "$yard/bin_ppl" "$yard/instances/cube_d03.ine")
echo "Start-up footprint (cube_d03.ine): polycone $p0 KiB, PPL $q0 KiB."
echo
echo "| instance | polycone peak RSS (KiB) | PPL peak RSS (KiB) | polycone / PPL | above start-up: polycone / PPL (KiB) | ratio |"
echo "|---|---|---|---|---|---|"
for f in $files; do
  p=$(peak "$pc" convert "$yard/instances/$f" --benchmark)
  q=$(peak "$yard/bin_ppl" "$yard/instances/$f")
  awk -v f="$f" -v p="$p" -v q="$q" -v p0="$p0" -v q0="$q0" 'BEGIN{
    dp = p - p0; dq = q - q0; if (dp < 0) dp = 0; if (dq < 1) dq = 1;
    printf "| %s | %d | %d | %.2f | %d / %d | %.2f |\n", f, p, q, p / q, dp, dq, dp / dq }'
done
