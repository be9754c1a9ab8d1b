# A metric scenario: the 8 m x 5 m storage room of data/ros/warehouse-room.yaml (0.05 m per pixel) with four
# robots 0.2 m in radius. `units: metres`: the robot's lengths and speeds below are metres and m/s, the starts
# points [x, y, yaw] of the map frame (its origin (-1, -0.5) m is the map's lower-left corner, y up the image).
# `map.cell_size: 0.5` plans and simulates in cells of 0.5 m (10 x 10 pixels; a cell is blocked when any of its
# pixels is), so that one robot fills one cell as the planners assume: radius 0.2 m = 0.4 cells, delta_min
# 0.4 m = 0.8 cells, v_max 0.5 m/s = 1 cell/s, the default scenario's geometry. fleet prints the conversion once.
# Without cell_size the same room runs in 0.05 m cells (a 4-cell radius), where the planners keep robots a cell,
# not a body, apart (docs/scenario.md, "Metric maps and units").
name: warehouse-room-metric
dt: 0.1
max_steps: 1500
units: metres

map:
  file: ../ros/warehouse-room.yaml
  unknown: occupied      # the unexplored corner stays blocked (the default, written out)
  cell_size: 0.5         # m: 16 x 10 cells

robots:
  starts:                # along the left wall, one per free row of cells, facing +x
    - [-0.25, 3.75, 0.0]
    - [-0.25, 2.75, 0.0]
    - [-0.25, 1.25, 0.0]
    - [-0.25, 0.25, 0.0]

limits:
  radius: 0.2            # m
  v_max: 0.5             # m/s
  omega_max: 2.0         # rad/s
  nominal_speed: 0.35    # m/s
  delta_min: 0.4         # m

tasks:
  count: 6
  slack: [20, 60]        # s
