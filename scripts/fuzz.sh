#!/usr/bin/env bash
# The fixed-iteration fuzz run: every fuzz target of BUILD (configured with -DFLEET_FUZZ=ON) on its seed files
# from data/, RUNS mutants each (default 2000), generator seed 1. Each input must end in success or a located
# input error (the exit-2 path); a crash, a sanitizer report or any other exception fails the run.
# usage: scripts/fuzz.sh BUILD [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz.sh BUILD [RUNS]}
runs=${2:-2000}
m=data/movingai
declare -A seeds=(
    [Scenario]="data/default.yaml data/scenarios"
    [MovingAiMap]="$m/maps/empty-8-8.map $m/maps/maze-32-32-2.map $m/maps/room-32-32-4.map"
    [MovingAiScen]="$m/scen/empty-8-8-even-10.scen $m/scen/room-32-32-4-even-10.scen"
    [RosMap]="data/ros/room-12-6.yaml"
    [Pgm]="data/ros/room-12-6.pgm"
    [QTable]="data/rl/q_table_default.txt"
    [AllocationInstance]="data/allocation/example.yaml"
    [BenchmarkLog]="data/bench/greedy-2-episodes.log"
)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
start=$SECONDS
for target in Scenario MovingAiMap MovingAiScen RosMap Pgm QTable AllocationInstance BenchmarkLog; do
    # A copy of the seeds: libFuzzer adds the inputs it finds to its corpus folder.
    mkdir -p "$work/$target"
    # shellcheck disable=SC2086
    cp -r ${seeds[$target]} "$work/$target/"
    TIMEFORMAT="fuzz_$target: $runs runs in %R s (CPU %U s user, %S s system)"
    time { TMPDIR=$work "$build/fuzz/fuzz_$target" -runs="$runs" -seed=1 "$work/$target" > "$work/$target.out" 2>&1 ||
        { cat "$work/$target.out"; echo "fuzz_$target failed"; exit 1; }; }
done
echo "fuzz run: 8 targets x $runs runs in $((SECONDS - start)) s"
