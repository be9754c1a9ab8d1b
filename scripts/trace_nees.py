#!/usr/bin/env python3
"""Filter consistency from `fleet run --trace` CSV files, independently of the filter's code.

Each trace is one episode: one row per robot per step with the true pose (x, y, theta), the belief mean
(mu_x, mu_y, mu_theta) and its covariance (P_xx, P_xy, P_xtheta, P_yy, P_ytheta, P_thetatheta). For every row the
script computes the NEES e^T P^-1 e with e = truth - mean (heading error wrapped to [-pi, pi)), averages it at each
step over the robot-runs of all traces that reach that step, and compares the average with the two-sided 95 %
band of a consistent 3-D filter, chi^2(3N) quantiles / N for N robot-runs (Bar-Shalom et al. 2001, section 5.4).

Exit code 0 when at least --min-fraction of the steps from --skip on are inside the band, 1 when fewer are, 2 on
bad input (a missing file, a missing column, a value that is not a number, a covariance that is not positive
definite), with one line naming the file and line.
"""
import argparse
import csv
import math
import sys

COLUMNS = ["step", "robot", "x", "y", "theta", "v", "omega", "mu_x", "mu_y", "mu_theta",
           "P_xx", "P_xy", "P_xtheta", "P_yy", "P_ytheta", "P_thetatheta"]


class InputError(Exception):
    pass


def lower_gamma_regularized(a, x):
    """P(a, x) = gamma(a, x) / Gamma(a): the series for x < a + 1, the continued fraction (Lentz) otherwise."""
    if x <= 0.0:
        return 0.0
    log_prefix = a * math.log(x) - x - math.lgamma(a)
    if x < a + 1.0:
        term = total = 1.0 / a
        n = a
        while abs(term) > abs(total) * 1e-15:
            n += 1.0
            term *= x / n
            total += term
        return total * math.exp(log_prefix)
    tiny = 1e-300
    b = x + 1.0 - a
    c = 1.0 / tiny
    d = 1.0 / b
    h = d
    i = 1
    while True:
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = tiny if abs(d) < tiny else d
        c = b + an / c
        c = tiny if abs(c) < tiny else c
        d = 1.0 / d
        delta = d * c
        h *= delta
        i += 1
        if abs(delta - 1.0) < 1e-15 or i > 100000:
            break
    return 1.0 - h * math.exp(log_prefix)


def chi2_quantile(q, dof):
    """The x with P(dof / 2, x / 2) = q, by bisection."""
    lo, hi = 0.0, max(10.0, 10.0 * dof)
    while lower_gamma_regularized(dof / 2.0, hi / 2.0) < q:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if lower_gamma_regularized(dof / 2.0, mid / 2.0) < q:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def wrap(angle):
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def nees_of_row(r):
    """e^T P^-1 e for the 3 x 3 symmetric P, by Cholesky; None when P is not positive definite."""
    e = [r["x"] - r["mu_x"], r["y"] - r["mu_y"], wrap(r["theta"] - r["mu_theta"])]
    p = [[r["P_xx"], r["P_xy"], r["P_xtheta"]],
         [r["P_xy"], r["P_yy"], r["P_ytheta"]],
         [r["P_xtheta"], r["P_ytheta"], r["P_thetatheta"]]]
    chol = [[0.0] * 3 for _ in range(3)]
    for i in range(3):
        for j in range(i + 1):
            s = p[i][j] - sum(chol[i][k] * chol[j][k] for k in range(j))
            if i == j:
                if s <= 0.0:
                    return None
                chol[i][i] = math.sqrt(s)
            else:
                chol[i][j] = s / chol[j][j]
    z = [0.0] * 3  # solve L z = e; then e^T P^-1 e = |z|^2
    for i in range(3):
        z[i] = (e[i] - sum(chol[i][k] * z[k] for k in range(i))) / chol[i][i]
    return sum(v * v for v in z)


def motion_class(r):
    if r["v"] == 0.0 and r["omega"] == 0.0:
        return "still"
    if r["v"] == 0.0:
        return "turn in place"
    return "driving"


def read_trace(path):
    """Rows of one trace as dicts of floats (activity kept as text)."""
    try:
        handle = open(path, newline="")
    except OSError as error:
        raise InputError(f"{path}: cannot open the trace ({error.strerror})")
    with handle:
        reader = csv.DictReader(handle)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise InputError(f"{path}:1: missing column(s) {', '.join(missing)}")
        rows = []
        for line, raw in enumerate(reader, start=2):
            row = {"activity": raw.get("activity", "")}
            for c in COLUMNS:
                try:
                    row[c] = float(raw[c])
                except (TypeError, ValueError):
                    raise InputError(f"{path}:{line}: {c}: not a number: {raw[c]!r}")
                if not math.isfinite(row[c]):
                    raise InputError(f"{path}:{line}: {c}: not finite: {raw[c]!r}")
            row["line"] = line
            rows.append(row)
        if not rows:
            raise InputError(f"{path}:2: the trace has no rows")
        return rows


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("traces", nargs="+", help="trace CSV files written by `fleet run --trace`")
    parser.add_argument("--skip", type=int, default=20, help="steps left out at the start (default 20)")
    parser.add_argument("--min-fraction", type=float, default=0.9,
                        help="fraction of the steps that must be inside the band (default 0.9)")
    parser.add_argument("--confidence", type=float, default=0.95, help="two-sided band probability (default 0.95)")
    args = parser.parse_args(argv)
    if args.skip < 0:
        print(f"--skip: must be >= 0, got {args.skip}", file=sys.stderr)
        return 2
    if not 0.0 <= args.min_fraction <= 1.0:
        print(f"--min-fraction: must be in [0, 1], got {args.min_fraction}", file=sys.stderr)
        return 2
    if not 0.0 < args.confidence < 1.0:
        print(f"--confidence: must be in (0, 1), got {args.confidence}", file=sys.stderr)
        return 2

    per_step = {}  # step -> [sum of NEES, robot-runs]
    per_class = {}  # motion class -> [sum, rows]
    per_activity = {}
    runs = 0
    try:
        for path in args.traces:
            rows = read_trace(path)
            runs += len({int(r["robot"]) for r in rows})
            for r in rows:
                value = nees_of_row(r)
                if value is None:
                    raise InputError(f"{path}:{r['line']}: the covariance is not positive definite")
                step = int(r["step"])
                if step < args.skip:
                    continue
                acc = per_step.setdefault(step, [0.0, 0])
                acc[0] += value
                acc[1] += 1
                for table, key in ((per_class, motion_class(r)), (per_activity, r["activity"])):
                    cell = table.setdefault(key, [0.0, 0])
                    cell[0] += value
                    cell[1] += 1
    except InputError as error:
        print(error, file=sys.stderr)
        return 2
    if not per_step:
        print(f"no step at or after --skip {args.skip} in the traces", file=sys.stderr)
        return 2

    tail = (1.0 - args.confidence) / 2.0
    bands = {}
    inside = below = above = 0
    total = 0.0
    for step in sorted(per_step):
        s, n = per_step[step]
        if n not in bands:
            bands[n] = (chi2_quantile(tail, 3 * n) / n, chi2_quantile(1.0 - tail, 3 * n) / n)
        lo, hi = bands[n]
        mean = s / n
        total += mean
        if mean < lo:
            below += 1
        elif mean > hi:
            above += 1
        else:
            inside += 1
    steps = len(per_step)
    fraction = inside / steps
    full = max(bands)
    print(f"traces: {len(args.traces)}, robot-runs: {runs}, steps from {args.skip}: {steps}")
    print(f"95 % band at {full} robot-runs: [{bands[full][0]:.3f}, {bands[full][1]:.3f}]")
    print(f"averaged NEES over the steps: {total / steps:.3f}")
    print(f"steps inside the band: {100.0 * fraction:.1f} % (below {100.0 * below / steps:.1f} %, "
          f"above {100.0 * above / steps:.1f} %)")
    for title, table in (("motion", per_class), ("activity", per_activity)):
        for key in sorted(table):
            s, n = table[key]
            print(f"  {title} {key}: mean NEES {s / n:.3f} over {n} rows")
    ok = fraction >= args.min_fraction
    print(("PASS" if ok else "FAIL") + f": {100.0 * fraction:.1f} % of the steps inside the band "
          f"(required {100.0 * args.min_fraction:.1f} %)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
