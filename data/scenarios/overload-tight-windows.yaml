# More tasks than four robots can serve: the default warehouse (Fig. 1 layout, 36 x 22) with 12 tasks released
# over the first 40 s, tight windows (deadline = earliest achievable finish + 2..12 s), long services and low
# success probabilities. The offline optimum is below "every task served" on most episodes, so the fraction
# of it that a policy reaches discriminates (docs/bench.md). Travel times use the speed robots achieve while
# moving in this scenario: distance over the time with a non-zero command, from `fleet run --trace` on
# development seeds 1..20, was 0.645 cells/s for greedy, 0.604 for greedy-feasible and 0.581 for scoba-cbs, so
# the optimum's 0.65 is as fast as the fastest policy moves (docs/bench.md).
# Run: fleet bench data/scenarios/overload-tight-windows.yaml --episodes 100 --seed 1001
name: overload-tight-windows
seed: 1
dt: 0.1
max_steps: 1000

map:
  generator:
    width: 36
    height: 22
    wall: 1
    aisle_width: 2
    cross_aisle_width: 2
    shelf_depth: 2
    shelf_length: [4, 8]
    spawn_depth: 3
    seed: 7

robots:
  count: 4

limits:
  nominal_speed: 0.65   # the speed the travel times (and the offline optimum) assume, cells/s

tasks:
  count: 12
  release: [0, 40]
  duration: [4, 8]
  utility: [10, 70]
  success: [0.3, 0.9]
  slack: [2, 12]
  avoid_spawn_zone: true
