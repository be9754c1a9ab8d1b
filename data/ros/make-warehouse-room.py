#!/usr/bin/env python3
"""Writes warehouse-room.pgm and warehouse-room.png: the same 8 m x 5 m storage room at 0.05 m per cell
(160 x 100 pixels), for warehouse-room.yaml and warehouse-room-png.yaml.

Made with `python3 data/ros/make-warehouse-room.py` (standard library only; the PNG is written by hand with
zlib, 8-bit grey, so that the reader's PNG path is checked against an encoder it shares nothing with).

Layout, image rows counted from the top (pixel values as a ROS map_server image: 254 free, 0 occupied,
205 unknown):
- walls 0.1 m thick (2 pixels) around the room;
- three shelf racks 5 m long and 0.5 m deep (100 x 10 pixels) from x = 1.5 m, with 0.75 m aisles between;
- two pillars 0.2 m square in the open area on the right;
- an unexplored corner (205, unknown) 1 m x 0.75 m at the top right, behind a partial wall.
"""
import os
import struct
import zlib

W, H = 160, 100
FREE, OCC, UNKNOWN = 254, 0, 205


def room():
    px = [[FREE] * W for _ in range(H)]

    def fill(x0, y0, w, h, v):
        for y in range(y0, y0 + h):
            for x in range(x0, x0 + w):
                px[y][x] = v

    fill(0, 0, W, 2, OCC)
    fill(0, H - 2, W, 2, OCC)
    fill(0, 0, 2, H, OCC)
    fill(W - 2, 0, 2, H, OCC)
    for y0 in (20, 45, 70):  # shelf racks
        fill(30, y0, 100, 10, OCC)
    fill(140, 40, 4, 4, OCC)  # pillars
    fill(140, 65, 4, 4, OCC)
    fill(138, 2, 20, 15, UNKNOWN)  # unexplored corner ...
    fill(136, 2, 2, 17, OCC)  # ... behind a partial wall
    fill(136, 17, 22, 2, OCC)
    return px


def write_pgm(path, px):
    with open(path, "wb") as f:
        f.write(b"P5\n# warehouse-room: 160 x 100 at 0.05 m/cell (make-warehouse-room.py)\n%d %d\n255\n" % (W, H))
        f.write(bytes(v for row in px for v in row))


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_png(path, px):
    raw = b"".join(b"\x00" + bytes(row) for row in px)  # filter type 0 on every row
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0)))  # 8-bit greyscale
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    px = room()
    write_pgm(os.path.join(here, "warehouse-room.pgm"), px)
    write_png(os.path.join(here, "warehouse-room.png"), px)
