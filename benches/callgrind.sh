#!/usr/bin/env bash
# Instruction count of one single-thread seaway pass of the equal-work mission, per
# (condition × frequency × station): stable on a noisy shared machine, unlike wall time.
#
#   bash benches/callgrind.sh [KERNEL_COUNT_BINARY] [seaway|full]
#
# Needs valgrind (Debian: apt-get install -y valgrind). The count includes loading the
# mission (a few million instructions, < 0.1 % of the pass).
set -eu
BIN=${1:-$(ls -t target/release/deps/kernel_count-* | grep -v '\.d$' | head -1)}
MODE=${2:-seaway}
OUT=$(mktemp)
valgrind --tool=callgrind --callgrind-out-file=$OUT.cg "$BIN" $MODE 1 1 > $OUT.txt 2> $OUT.err
IR=$(grep -E '^(summary|totals):' $OUT.cg | head -1 | awk '{print $2}')
CELLS=$(sed -E 's/.*: ([0-9]+) conditions x ([0-9]+) frequencies x ([0-9]+) stations.*/\1 \2 \3/' $OUT.txt | awk '{print $1*$2*$3}')
echo "$MODE: $IR instructions, $CELLS cells, $(awk -v a=$IR -v b=$CELLS 'BEGIN{printf "%.1f", a/b}') instructions per cell"
rm -f $OUT $OUT.cg $OUT.txt $OUT.err
