# The PNG twin of warehouse-room.yaml: an 8 m x 5 m storage room, 0.05 m per cell (160 x 100), its lower-left pixel at
# (-1, -0.5) m. Made by make-warehouse-room.py.
image: warehouse-room.png
resolution: 0.05
origin: [-1.0, -0.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
