# A League of Robot Runners style problem on the MovingAI warehouse-20-40-10-2-2 (data/lorr: 1000 agents, 20000
# tasks in the LoRR file formats): the first 200 agents as robots, tasks revealed in file order, numTasksReveal x
# robots at a time, for 10 simulated minutes. The files give no windows or values: durations, utilities and
# success probabilities come from the ranges below. Noise and the gated EKF as in the default scenario; the
# coordinated policies replan only what an event changes, with a bounded allocation (docs/scenario.md).
# Run: fleet run data/scenarios/lifelong-lorr-warehouse.yaml --timing --json -
name: lifelong-lorr-warehouse-20-40-10-2-2
seed: 1
dt: 0.1

map:
  lorr: ../lorr/warehouse-20-40-10-2-2/warehouse-20-40-10-2-2_1000.json

robots:
  count: 200

noise:
  sigma_v: 0.03
  sigma_omega: 0.03

estimation:
  mode: gated

tasks:
  stream:
    horizon: 600
  duration: [2, 5]
  utility: [10, 70]
  success: [0.7, 1.0]

policy:
  replan: changed
  planning_budget: 0.5
  candidates: 3
