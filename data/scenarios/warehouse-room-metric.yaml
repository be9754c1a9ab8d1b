# A metric scenario: the 8 m x 5 m storage room of data/ros/warehouse-room.yaml (0.05 m per cell) with four
# robots 0.2 m in radius. `units: metres`: the robot's lengths and speeds below are metres and m/s, the starts
# points [x, y, yaw] of the map frame (its origin (-1, -0.5) m is the map's lower-left corner, y up the image).
# fleet converts them to cells once and prints the conversion: radius 0.2 m = 4 cells, v_max 0.1 m/s = 2 cells/s.
# The waypoint controller is tuned to about a cell per second: at 10 cells/s (0.5 m/s here) robots circle their
# waypoints, so the speeds stay near it.
name: warehouse-room-metric
dt: 0.1
max_steps: 3000
units: metres

map:
  file: ../ros/warehouse-room.yaml
  unknown: occupied      # the unexplored corner stays blocked (the default, written out)

robots:
  starts:                # the dock along the left wall, 1 m apart, facing +x
    - [-0.5, 4.0, 0.0]
    - [-0.5, 3.0, 0.0]
    - [-0.5, 2.0, 0.0]
    - [-0.5, 1.0, 0.0]

limits:
  radius: 0.2            # m
  v_max: 0.1             # m/s
  omega_max: 2.0         # rad/s
  nominal_speed: 0.06    # m/s
  delta_min: 0.45        # m

tasks:
  count: 6
  slack: [60, 200]       # s: crossing the room at 1.2 cells/s takes about two minutes
