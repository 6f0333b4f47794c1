#!/usr/bin/python3
"""How close a run came to the energy guard (run.max_energy_error), from its timeseries.csv.

For each run directory (written with run.output_every = 1, so that every step is a row) this
prints the largest value, and the step where it occurred, of the two forms of the guard's measure
from its first check n0 = ceil(sqrt(10 / bound)) on:

  whole:  |residual(n)| / largest |term| at step n   (the guard's first form)
  drift:  |residual(n) - residual(n0)| / largest |term| over steps 0..n   (the guard now)

with the energy budget of SPEC §6: residual = dE_kin + dE_int + dE_spring - (W_drive +
W_dissipation + W_load + W_interface), the stored energies counted from step 0.

  scripts/energy_guard_margin.py [--bound 1e-3] RUN_DIR...
"""
import argparse
import csv
import math
import sys
from pathlib import Path

STORED = ("E_kin_J", "E_int_J", "E_spring_J")
WORKS = ("W_drive_J", "W_dissipation_J", "W_load_J", "W_interface_J")


def budget(rows):
    """(step, residual, largest |term|) of every row."""
    start = [float(rows[0][k]) for k in STORED]
    out = []
    for r in rows:
        terms = [float(r[k]) - s for k, s in zip(STORED, start)] + [float(r[k]) for k in WORKS]
        residual = sum(terms[:3]) - sum(terms[3:])
        out.append((int(r["step"]), residual, max(abs(t) for t in terms)))
    return out


def margins(rows, first_check):
    steps = budget(rows)
    if any(b - a != 1 for a, b in zip((s for s, _, _ in steps), (s for s, _, _ in steps[1:]))):
        raise ValueError("the time series does not hold every step (run.output_every = 1 needed)")
    reference = next((res for s, res, _ in steps if s == first_check), None)
    if reference is None:
        raise ValueError(f"the run ends before the guard's first check (step {first_check})")
    whole = drift = (0.0, None)
    scale_max = 0.0
    for step, residual, scale in steps:
        scale_max = max(scale_max, scale)
        if step < first_check:
            continue
        w = abs(residual) / scale if scale > 0 else math.inf
        d = abs(residual - reference) / scale_max if scale_max > 0 else math.inf
        whole = max(whole, (w, step), key=lambda p: p[0])
        drift = max(drift, (d, step), key=lambda p: p[0])
    return whole, drift


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bound", type=float, default=1e-3, help="run.max_energy_error")
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args(argv)
    first_check = math.ceil(math.sqrt(10.0 / args.bound))
    print(f"guard's first check n0 = {first_check} (bound {args.bound:g})")
    print(f"{'run':40s} {'steps':>6s} {'whole':>9s} {'at':>6s} {'drift':>9s} {'at':>6s}")
    status = 0
    for run in args.runs:
        try:
            with open(run / "timeseries.csv", newline="") as f:
                rows = list(csv.DictReader(f))
            (w, ws), (d, ds) = margins(rows, first_check)
        except (OSError, ValueError, KeyError) as e:
            print(f"{str(run):40s} cannot be measured: {e}", file=sys.stderr)
            status = 1
            continue
        print(f"{str(run):40s} {len(rows) - 1:6d} {w:9.3g} {ws:6d} {d:9.3g} {ds:6d}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
