#!/usr/bin/python3
"""Plot a tribosph run like Fig. 2 of the paper.

Usage: /usr/bin/python3 scripts/plot_friction.py RUN_DIR [--out PNG]

Reads RUN_DIR/timeseries.csv (columns sliding_m, F_fri_N, F_nor_N, CoF; SPEC §9) and, if
present, RUN_DIR/summary.json (n_particles, a_cg_m, mean_cof for the title). Draws three rows,
F_fri (µN, eq. 13), F_nor (µN, eq. 14) and CoF (eq. 15) against the sliding distance V t (µm),
with a dotted vertical line at every multiple of a_CG so the peak spacing can be compared with
the lattice constant. Writes RUN_DIR/friction.png unless --out is given. Exit status 2 when an
input file or column is missing.
"""

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

COLUMNS = ("sliding_m", "F_fri_N", "F_nor_N", "CoF")


def fail(message):
    print(f"plot_friction.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_timeseries(path):
    """Columns of a tribosph CSV file as a dict name -> array ('#' lines are comments)."""
    if not path.is_file():
        fail(f"{path}: no such file")
    lines = [ln for ln in path.read_text().splitlines() if ln.strip() and ln.lstrip()[0] != "#"]
    if not lines:
        fail(f"{path}: no header line")
    names = [name.strip() for name in lines[0].split(",")]
    missing = [c for c in COLUMNS if c not in names]
    if missing:
        fail(f"{path}: missing column(s) {', '.join(missing)}")
    if len(lines) < 2:
        fail(f"{path}: no data rows")
    try:
        data = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    except ValueError as e:
        fail(f"{path}: {e}")
    if data.shape[1] != len(names):
        fail(f"{path}: {data.shape[1]} values per row, header has {len(names)} columns")
    return {name: data[:, i] for i, name in enumerate(names)}


def read_summary(path):
    """summary.json as a dict, or {} if it is absent or unreadable."""
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def title(summary):
    parts = []
    if summary.get("n_particles") is not None:
        parts.append(f"N = {summary['n_particles']}")
    if summary.get("a_cg_m") is not None:
        parts.append(f"a_CG = {summary['a_cg_m'] * 1e6:.4g} µm")
    if summary.get("mean_cof") is not None:
        parts.append(f"mean CoF = {summary['mean_cof']:.3g}")
    return ", ".join(parts)


def plot(series, summary, out):
    x_um = series["sliding_m"] * 1e6
    rows = (
        (series["F_fri_N"] * 1e6, "F_fri (µN)"),
        (series["F_nor_N"] * 1e6, "F_nor (µN)"),
        (series["CoF"], "CoF"),
    )
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
    a_cg = summary.get("a_cg_m")
    for ax, (y, label) in zip(axes, rows):
        ax.plot(x_um, y, lw=0.8)
        ax.set_ylabel(label)
        if a_cg:
            a_um = a_cg * 1e6
            for k in range(int(np.ceil(x_um.min() / a_um)), int(np.floor(x_um.max() / a_um)) + 1):
                ax.axvline(k * a_um, color="grey", ls=":", lw=0.7)
    axes[-1].set_xlabel("sliding distance V t (µm)")
    if summary:
        axes[0].set_title(title(summary))
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path, help="output directory of `tribosph run`")
    parser.add_argument("--out", type=Path, help="PNG file (default RUN_DIR/friction.png)")
    args = parser.parse_args()

    series = read_timeseries(args.run_dir / "timeseries.csv")
    summary = read_summary(args.run_dir / "summary.json")
    out = args.out or args.run_dir / "friction.png"
    plot(series, summary, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
