#!/usr/bin/env python3
"""Closest approaches in a `fleet run --trace` CSV file, independently of fleet's collision code.

Reads a MovingAI .map (free cells '.', 'G' and 'S'; every other character an obstacle; the map's edge counts as an
obstacle) and a trace (one row per robot per step with the true position x, y in cells). For every row it computes
the distance from the robot's centre to the nearest obstacle cell's unit square, less the robot radius (the body's
clearance to the shelves, negative when it overlaps one), and for every step the smallest distance between two
robots' centres. It prints the smallest of each with the step and robots where it occurred, and how many rows and
robot pairs fall below the given thresholds.

    scripts/trace_clearance.py MAP TRACE [--radius 0.4] [--delta-min 0.8]

Exit code 0, or 2 on bad input (a missing file, a map that is not in the MovingAI format, a missing column, a
value that is not a number), with one line naming the file and line.
"""
import argparse
import collections
import csv
import math
import sys


class InputError(Exception):
    pass


def read_map(path):
    try:
        with open(path) as f:
            lines = [line.rstrip("\r\n") for line in f]
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    try:
        height = int(lines[1].split()[1])
        width = int(lines[2].split()[1])
    except (IndexError, ValueError):
        raise InputError(f"{path}:2: not a MovingAI map (expected 'height H' and 'width W' on lines 2 and 3)")
    rows = lines[4:4 + height]
    if len(rows) != height or any(len(r) < width for r in rows):
        raise InputError(f"{path}: fewer than {height} rows of {width} cells after line 4")
    return width, height, [[c not in ".GS" for c in r[:width]] for r in rows]


def obstacle_distance(width, height, blocked, x, y, reach=2):
    """Distance from (x, y) to the nearest obstacle square within reach cells (the map's edge included)."""
    cx, cy = math.floor(x), math.floor(y)
    best = float(reach)
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            c, r = cx + dx, cy + dy
            if 0 <= c < width and 0 <= r < height and not blocked[r][c]:
                continue
            px = min(max(x, c), c + 1.0)
            py = min(max(y, r), r + 1.0)
            best = min(best, math.hypot(px - x, py - y))
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("map")
    parser.add_argument("trace")
    parser.add_argument("--radius", type=float, default=0.4, help="robot radius (cells)")
    parser.add_argument("--delta-min", type=float, default=0.8, help="robot-robot separation (cells)")
    args = parser.parse_args()
    try:
        width, height, blocked = read_map(args.map)
        try:
            f = open(args.trace, newline="")
        except OSError as e:
            raise InputError(f"{args.trace}: {e.strerror}")
        closest_obstacle = (float("inf"), None, None)
        touching = 0
        steps = collections.defaultdict(list)
        with f:
            reader = csv.DictReader(f)
            for name in ("step", "robot", "x", "y"):
                if name not in (reader.fieldnames or []):
                    raise InputError(f"{args.trace}:1: no column '{name}'")
            for row in reader:
                try:
                    step, robot = int(row["step"]), int(row["robot"])
                    x, y = float(row["x"]), float(row["y"])
                except (TypeError, ValueError):
                    raise InputError(f"{args.trace}:{reader.line_num}: step, robot, x or y is not a number")
                clearance = obstacle_distance(width, height, blocked, x, y) - args.radius
                if clearance < closest_obstacle[0]:
                    closest_obstacle = (clearance, step, robot)
                if clearance < 0.0:
                    touching += 1
                steps[step].append((robot, x, y))
    except InputError as e:
        print(f"trace_clearance.py: {e}", file=sys.stderr)
        return 2
    closest_pair = (float("inf"), None, None, None)
    pairs_below = 0
    for step, robots in steps.items():
        cells = collections.defaultdict(list)
        for r in robots:
            cells[(math.floor(r[1]), math.floor(r[2]))].append(r)
        for robot, x, y in robots:
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for other, ox, oy in cells[(math.floor(x) + dx, math.floor(y) + dy)]:
                        if other <= robot:
                            continue
                        d = math.hypot(ox - x, oy - y)
                        if d < args.delta_min:
                            pairs_below += 1
                        if d < closest_pair[0]:
                            closest_pair = (d, step, robot, other)
    c, s, r = closest_obstacle
    print(f"closest body to an obstacle: clearance {c:.4f} cells (step {s}, robot {r}); "
          f"{touching} robot-steps overlapping one")
    d, s, a, b = closest_pair
    if s is None:
        print("closest robots: none within a cell of each other")
    else:
        print(f"closest robots: {d:.4f} cells apart (step {s}, robots {a} and {b}); "
              f"{pairs_below} robot-pair steps below delta_min {args.delta_min:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
