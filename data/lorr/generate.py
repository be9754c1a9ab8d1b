#!/usr/bin/env python3
"""Writes a League of Robot Runners (LoRR) style problem on a MovingAI map: a problem JSON, an agents file and a
tasks file in the LoRR formats (agents: the count, then one row-major cell index row * width + column per line;
tasks: the count, then one cell index per line). Cells are drawn with Python's random.Random(seed) from the
largest 4-connected component of the map's free cells ('.'); agents get distinct cells, tasks any cell of it.

    data/lorr/generate.py MAP OUTDIR --agents 200 --tasks 2000 --seed 1 --reveal 1
"""
import argparse
import json
import os
import random


def read_map(path):
    with open(path) as f:
        lines = [line.rstrip("\r\n") for line in f]
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    rows = lines[4:4 + height]
    return width, height, rows


def largest_component(width, height, rows):
    label = [[-1] * width for _ in range(height)]
    best = []
    for y in range(height):
        for x in range(width):
            if rows[y][x] != "." or label[y][x] >= 0:
                continue
            component, stack = [], [(x, y)]
            label[y][x] = len(best)
            while stack:
                cx, cy = stack.pop()
                component.append((cx, cy))
                for nx, ny in ((cx + 1, cy), (cx - 1, cy), (cx, cy + 1), (cx, cy - 1)):
                    if 0 <= nx < width and 0 <= ny < height and rows[ny][nx] == "." and label[ny][nx] < 0:
                        label[ny][nx] = 0
                        stack.append((nx, ny))
            if len(component) > len(best):
                best = component
    return sorted(best, key=lambda c: (c[1], c[0]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("map")
    parser.add_argument("outdir")
    parser.add_argument("--agents", type=int, default=200)
    parser.add_argument("--tasks", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--reveal", type=float, default=1.0, help="numTasksReveal")
    args = parser.parse_args()

    width, height, rows = read_map(args.map)
    cells = [y * width + x for x, y in largest_component(width, height, rows)]
    rng = random.Random(args.seed)
    agents = rng.sample(cells, args.agents)
    tasks = [rng.choice(cells) for _ in range(args.tasks)]

    os.makedirs(args.outdir, exist_ok=True)
    name = os.path.splitext(os.path.basename(args.map))[0]
    with open(os.path.join(args.outdir, f"{name}_{args.agents}.agents"), "w") as f:
        f.write(f"{len(agents)}\n" + "".join(f"{a}\n" for a in agents))
    with open(os.path.join(args.outdir, f"{name}.tasks"), "w") as f:
        f.write(f"{len(tasks)}\n" + "".join(f"{t}\n" for t in tasks))
    problem = {
        "mapFile": os.path.relpath(args.map, args.outdir),
        "agentFile": f"{name}_{args.agents}.agents",
        "teamSize": args.agents,
        "taskFile": f"{name}.tasks",
        "numTasksReveal": args.reveal,
        "taskAssignmentStrategy": "roundrobin",
    }
    with open(os.path.join(args.outdir, f"{name}_{args.agents}.json"), "w") as f:
        json.dump(problem, f, indent=4)
        f.write("\n")


if __name__ == "__main__":
    main()
