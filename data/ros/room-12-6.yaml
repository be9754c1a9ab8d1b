# A ROS map_server map: a 12 x 6 room with a shelf (room-12-6.pgm), 5 cm per cell.
image: room-12-6.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
