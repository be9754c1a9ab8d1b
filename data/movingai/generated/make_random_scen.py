#!/usr/bin/env python3
"""Writes a MovingAI-format .scen with N agents on a MovingAI .map: distinct random start cells and distinct random
goal cells, all in the map's largest 4-connected component of free cells ('.' and 'G'), drawn by a seeded
splitmix64 generator (so the file depends only on the map, N and the seed, not on the Python version). Each line is
bucket, map name, width, height, start x, start y, goal x, goal y, and the 4-connected BFS distance from start to
goal (bucket = distance // 4). Unlike the MovingAI files, whose ninth field is the 8-connected octile distance, the
ninth field here is the 4-connected distance MAPF uses.

Usage: make_random_scen.py MAP N SEED OUT
"""

import collections
import os
import sys

MASK = (1 << 64) - 1


class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def below(self, n):
        """Uniform in [0, n) by rejection (no modulo bias)."""
        limit = (1 << 64) - ((1 << 64) % n)
        while True:
            r = self.next()
            if r < limit:
                return r % n


def fail(msg):
    sys.stderr.write(msg + "\n")
    sys.exit(2)


def read_map(path):
    with open(path) as f:
        lines = f.read().splitlines()
    if len(lines) < 4 or not lines[1].startswith("height ") or not lines[2].startswith("width ") or lines[3] != "map":
        fail(f"{path}:1: header: expected 'type', 'height H', 'width W', 'map'")
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    rows = lines[4 : 4 + height]
    if len(rows) != height or any(len(r) != width for r in rows):
        fail(f"{path}:5: grid: expected {height} rows of {width} characters")
    return width, height, rows


def neighbours(free, width, height, c):
    x, y = c % width, c // width
    for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        nx, ny = x + dx, y + dy
        if 0 <= nx < width and 0 <= ny < height and free[ny * width + nx]:
            yield ny * width + nx


def bfs(free, width, height, source):
    dist = {source: 0}
    queue = collections.deque([source])
    while queue:
        c = queue.popleft()
        for v in neighbours(free, width, height, c):
            if v not in dist:
                dist[v] = dist[c] + 1
                queue.append(v)
    return dist


def main():
    if len(sys.argv) != 5:
        fail("usage: make_random_scen.py MAP N SEED OUT")
    map_path, out_path = sys.argv[1], sys.argv[4]
    try:
        n, seed = int(sys.argv[2]), int(sys.argv[3])
    except ValueError:
        fail("make_random_scen.py: N and SEED must be integers")
    width, height, rows = read_map(map_path)
    free = [rows[c // width][c % width] in ".G" for c in range(width * height)]
    # The largest component (ties: the one holding the lowest cell index).
    label = [-1] * (width * height)
    components = []
    for c in range(width * height):
        if free[c] and label[c] < 0:
            cells = list(bfs(free, width, height, c).keys())
            for v in cells:
                label[v] = len(components)
            components.append(sorted(cells))
    if not components:
        fail(f"{map_path}: map: no free cell")
    largest = max(components, key=len)
    if n < 1 or n > len(largest):
        fail(f"make_random_scen.py: N: must be in 1 .. {len(largest)} (the largest component's cells)")
    rng = SplitMix64(seed)

    def distinct(count):
        # Partial Fisher-Yates over the component's cells.
        pool = list(largest)
        for i in range(count):
            j = i + rng.below(len(pool) - i)
            pool[i], pool[j] = pool[j], pool[i]
        return pool[:count]

    starts = distinct(n)
    goals = distinct(n)
    name = os.path.basename(map_path)
    out = ["version 1"]
    for s, g in zip(starts, goals):
        d = bfs(free, width, height, g)[s]
        out.append(f"{d // 4}\t{name}\t{width}\t{height}\t{s % width}\t{s // width}\t{g % width}\t{g // width}\t{d}.00000000")
    with open(out_path, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
