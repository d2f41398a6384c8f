#!/bin/bash
# Compares two builds of a benchmark on a machine whose speed drifts: runs them alternately,
# ROUNDS times each (--benchmark_min_time=0.4), pinned to one processor (AB_CPU, default 0: the
# virtual processors of a shared machine can differ in speed by half), and prints the minimum,
# median and maximum time per iteration of each. docs/performance.md gives its numbers this way.
#   bench/ab.sh FILTER BINARY_A BINARY_B [ROUNDS]
#   bench/ab.sh 'BM_DecisionMaking4State$' old/bench/phormica_bench_sim build/release/bench/phormica_bench_sim 8
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
filter=$1 a=$2 b=$3 rounds=${4:-8}
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "ab.sh: $bin is not an executable" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for _ in $(seq "$rounds"); do
  for side in A B; do
    bin=$a
    [ "$side" = B ] && bin=$b
    taskset -c "${AB_CPU:-0}" "$bin" --benchmark_filter="$filter" --benchmark_min_time=0.4 2>/dev/null |
      awk '/^BM_/ {print $2, $3; exit}' >>"$tmp/$side"
  done
done
for side in A B; do
  if [ ! -s "$tmp/$side" ]; then
    echo "ab.sh: no benchmark matches '$filter'" >&2
    exit 1
  fi
  sort -n "$tmp/$side" | awk -v s="$side" '{t[NR] = $1; u = $2}
    END {printf "%s: min %.3g median %.3g max %.3g %s (%d runs)\n", s, t[1], t[int((NR + 1) / 2)], t[NR], u, NR}'
done
