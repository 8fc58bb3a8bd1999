#!/usr/bin/env bash
# Side-by-side equal-work timing and instruction counts: this worktree against today's main.
#
#   bash benches/compare-main.sh [BASE_COMMIT] [REPEATS]
#
# Builds BASE_COMMIT (default main) in a temporary worktree /tmp/perf-base with its own
# target dir (it must be its own: cargo gives both trees' crates the same file names, so a
# shared target dir silently runs one tree's code for both), gives it this tree's
# kernel_count bench — with the per-condition seaway part of benches/common/base_seaway.rs
# if the base has no `Mission::condition_results` (8cad07c, where issue 12 measured) — then
# runs both, one thread, best of REPEATS; with CALLGRIND=1 also the instruction counts
# (benches/callgrind.sh). Nothing in the base worktree is committed.
set -eu
BASE=${1:-main}; REP=${2:-5}
HERE=$(pwd); B=/tmp/perf-base
[ -d $B ] || git worktree add --detach $B $BASE
mkdir -p $B/benches/common $B/benches/data
cp benches/data/equal-work.yaml $B/benches/data/
cp benches/kernel_count.rs $B/benches/
if grep -q 'fn condition_results' $B/src/mission/run.rs; then
  cp benches/common/mod.rs $B/benches/common/mod.rs
else
  sed '/^pub fn seaway_part/,$d' benches/common/mod.rs > $B/benches/common/mod.rs
  cat benches/common/base_seaway.rs >> $B/benches/common/mod.rs
fi
# The base may predate `Mission::frequency_grid`: count its frequencies on the default grid.
grep -q 'pub frequency_grid' $B/src/mission/mod.rs || sed -i "s/&m\.frequency_grid\b/\&acv_loads::environment::GridSpec::default()/" $B/benches/common/mod.rs
grep -q kernel_count $B/Cargo.toml || printf '\n[[bench]]\nname = "kernel_count"\nharness = false\n' >> $B/Cargo.toml
(cd $B && CARGO_TARGET_DIR=$B/target cargo bench --no-run --bench kernel_count -q 2>&1 | grep -v Executable || true)
cargo bench --no-run --bench kernel_count -q 2>&1 | grep -v Executable || true
bin() { ls -t $1/target/release/deps/kernel_count-* | grep -v '\.d$' | head -1; }
BB=$(bin $B); HB=$(bin $HERE)
for mode in seaway full; do
  echo "main  $(cd $B && $BB $mode $REP 1)"
  echo "this  $(cd $HERE && $HB $mode $REP 1)"
done
if [ "${CALLGRIND:-0}" = 1 ]; then
  echo "main  $(cd $B && bash $HERE/benches/callgrind.sh $BB)"
  echo "this  $(bash benches/callgrind.sh $HB)"
fi
