#!/usr/bin/env bash
# Two threads against one on the ten largest yardstick conversions (the issue's measure),
# beside what the machine allows: core_probe first and last, since on a virtual machine two
# processors may be two hardware threads of one core, or shared, and that can change
# within the hour. Time: `polycone convert --benchmark`'s best batch (BENCH_TARGET=0.3).
#   bench/threads/measure.sh POLYCONE INSTANCES   (INSTANCES: the yardstick's gen.py output)
set -euo pipefail
cli=$(realpath "$1")
dir=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
c++ -O2 -pthread "$here/core_probe.cpp" -o "$tmp/core_probe"
"$tmp/core_probe" | sed 's/^/probe before: /'
echo "| input | 1 thread ms | 2 threads ms | 1 / 2 |"
echo "|---|---:|---:|---:|"
cd "$dir"
for f in cwc_box_k48_e8.ine cyclic_d6_n020.ine cwc_box_k24_e8.ine cwc_2feet_e8.ine \
  randsph_d6_m200.ine randsph_d6_m128.ine cwc_box_k06_e8.ine cube_d12.ext \
  cyclic_d8_n014.ine randhs_d6_m200.ext; do
  a=$(BENCH_TARGET=0.3 "$cli" convert "$f" --benchmark --threads 1 2>/dev/null | cut -f7)
  b=$(BENCH_TARGET=0.3 "$cli" convert "$f" --benchmark --threads 2 2>/dev/null | cut -f7)
  echo "$f $a $b"
done | awk '{ r = $2 / $3; s += log(r); printf "| %s | %.1f | %.1f | %.2f |\n", $1, $2 / 1e3, $3 / 1e3, r }
            END { printf "| geometric mean | | | **%.2f** |\n", exp(s / NR) }'
"$tmp/core_probe" | sed 's/^/probe after: /'
