# fleet default scenario: the setting of the paper's Table I (6 tasks, episodes of up to 1000 steps).
# Units: cells for lengths, seconds for times, radians for angles. Every key is documented in
# docs/scenario.md; omitted keys take the defaults listed there.
name: default-warehouse
seed: 1                # episode seed when --seed is not given
dt: 0.1                # simulation step (s): 1000 steps = 100 s
max_steps: 1000

map:
  generator:           # the Fig. 1 layout: walls, shelf rows, aisles, cross-aisles, spawn zone
    width: 36
    height: 22
    wall: 1
    aisle_width: 2
    cross_aisle_width: 2
    shelf_depth: 2
    shelf_length: [4, 8]
    spawn_depth: 3
    seed: 7            # the layout is fixed across episodes; tasks, starts and noise follow the episode seed

robots:
  count: 4             # start cells drawn per episode seed inside the spawn zone

limits:
  v_max: 1.0           # cells/s
  omega_max: 2.0       # rad/s
  radius: 0.4          # r_rob (cells): inflation radius and disc footprint
  footprint: disc      # disc | box
  delta_min: 0.8       # robot-robot separation below which a collision is counted (eq. 19)
  nominal_speed: 0.65  # travel-time speed (cells/s); robots average about 0.70 while moving, less with waits

controller:
  k_v: 1.0
  k_omega: 2.5
  waypoint_tolerance: 0.1
  arrival_tolerance: 0.1
  heading_scaling: true
  heading_gate: 0.1
  straight_run_speed: true

noise:
  sigma_v: 0.03        # std dev of the executed v around the command (cells/s)
  sigma_omega: 0.03    # std dev of the executed omega (rad/s)

tasks:
  count: 6
  release: [0, 30]     # r_j uniform (s)
  duration: [2, 5]     # Delta_j uniform (s)
  utility: [10, 70]    # u_j uniform
  success: [0.7, 1.0]  # p_j uniform
  slack: [10, 50]      # d_j = earliest achievable finish + slack (s)
  avoid_spawn_zone: true
