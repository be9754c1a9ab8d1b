# Lifelong warehouse: the MovingAI warehouse-20-40-10-2-2 (340 x 164 cells, one-cell aisles) with 200 robots and
# a Poisson stream of tasks for 10 simulated minutes; each task becomes known to the policies at its release.
# Actuation noise and the gated EKF as in the default scenario.
# Run: fleet run data/scenarios/lifelong-warehouse.yaml --policy scoba-cbs --timing --json -
name: lifelong-warehouse-20-40-10-2-2
seed: 1
dt: 0.1

map:
  file: ../movingai/maps/warehouse-20-40-10-2-2.map

robots:
  count: 200

noise:
  sigma_v: 0.03
  sigma_omega: 0.03

estimation:
  mode: gated

tasks:
  stream:
    horizon: 600          # 10 simulated minutes: the episode's length (6000 steps of dt)
    arrivals:
      poisson: 0.5        # tasks per second, about 300 in the horizon
  duration: [2, 5]
  utility: [10, 70]
  success: [0.7, 1.0]
  slack: [240, 600]       # deadline = earliest finish from the robots' starts + slack

# The coordinated policies (scoba-cbs, ...) replan at each event only the robots it changes, SIPP against the kept
# plans, within 0.5 s; the allocation sees the 3 robots that can start each open task first (docs/scenario.md).
policy:
  replan: changed
  planning_budget: 0.5
  candidates: 3
