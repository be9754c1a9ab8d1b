# A League of Robot Runners style problem on the denser MovingAI warehouse-10-20-10-2-1 (161 x 63 cells, 5699 free,
# one-cell aisles; data/lorr: 1000 agents, 20000 tasks in the LoRR file formats): the first 500 agents as robots,
# tasks revealed in file order, numTasksReveal x robots at a time, for 2 simulated minutes. Durations, utilities and
# success probabilities come from the ranges below. Noise and the gated EKF as in the default scenario; the
# coordinated policies replan only what an event changes, with a bounded allocation (docs/scenario.md). Where the
# fleet congests: fleet bench data/scenarios/lifelong-lorr-warehouse-dense.yaml --robots 50,100,200,500,1000 ...
# Run: fleet run data/scenarios/lifelong-lorr-warehouse-dense.yaml --policy scoba-cbs --timing --json -
name: lifelong-lorr-warehouse-10-20-10-2-1
seed: 1
dt: 0.1

map:
  lorr: ../lorr/warehouse-10-20-10-2-1/warehouse-10-20-10-2-1_1000.json

robots:
  count: 500

noise:
  sigma_v: 0.03
  sigma_omega: 0.03

estimation:
  mode: gated

tasks:
  stream:
    horizon: 120
  duration: [2, 5]
  utility: [10, 70]
  success: [0.7, 1.0]

policy:
  replan: changed
  planning_budget: 0.5
  candidates: 3
