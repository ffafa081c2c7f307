#!/usr/bin/env bash
# One process against `mpirun -n 2` on reverse-search conversions: wall and processor
# seconds (/usr/bin/time over mpirun counts both ranks), each rank's processor seconds and
# seconds waited for work (POLYCONE_MPI_PROFILE), and whether the bytes are the same.
#   bench/mpi/measure.sh POLYCONE FILE...   (e.g. the yardstick's cube_d08.ext)
set -euo pipefail
cli=$1
shift
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| input | 1 process wall s | 1 process cpu s | 2 ranks wall s | 2 ranks cpu s (both) | cpu overhead | wall ratio | rank 0 cpu / waited s | rank 1 cpu / waited s | jobs (rank 0, 1) | same bytes |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for f in "$@"; do
  /usr/bin/time -f "%e %U %S" -o "$tmp/t1" "$cli" convert "$f" --method rs -o "$tmp/one" 2>/dev/null
  POLYCONE_MPI_PROFILE=1 /usr/bin/time -f "%e %U %S" -o "$tmp/t2" \
    mpirun --oversubscribe -n 2 "$cli" convert "$f" --method rs -o "$tmp/two" 2>"$tmp/err"
  same=no
  cmp -s "$tmp/one" "$tmp/two" && same=yes
  read -r w1 u1 s1 <"$tmp/t1"
  read -r w2 u2 s2 <"$tmp/t2"
  r0=$(grep "mpi rank 0:" "$tmp/err" | sed 's/.*, \([0-9.]*\) s waited, \([0-9.]*\) processor s/\2 \/ \1/')
  r1=$(grep "mpi rank 1:" "$tmp/err" | sed 's/.*, \([0-9.]*\) s waited, \([0-9.]*\) processor s/\2 \/ \1/')
  j0=$(grep "mpi rank 0:" "$tmp/err" | sed 's/.*: \([0-9]*\) jobs.*/\1/')
  j1=$(grep "mpi rank 1:" "$tmp/err" | sed 's/.*: \([0-9]*\) jobs.*/\1/')
  awk -v f="$(basename "$f")" -v w1="$w1" -v c1="$(echo "$u1 + $s1" | bc)" -v w2="$w2" \
    -v c2="$(echo "$u2 + $s2" | bc)" -v r0="$r0" -v r1="$r1" -v j="$j0, $j1" -v same="$same" \
    'BEGIN { printf "| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %s | %s | %s |\n", f, w1, c1, w2, c2, c2 / c1, w1 / w2, r0, r1, j, same }'
done
