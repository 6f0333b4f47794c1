"""Figures of tribosph runs. `python3 -m tribosph.plot RUN_DIR [--out PNG]` draws the Fig. 2-style
plot of a run (what `make run` writes as RUN_DIR/friction.png): F_fri (µN, eq. 13), F_nor (µN,
eq. 14) and CoF (eq. 15) against the sliding distance V t (µm), a dotted line at every multiple
of a_CG. Exit status 2 when an input file or column is missing.
"""
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from .readers import Run  # noqa: E402

COLUMNS = ("sliding_m", "F_fri_N", "F_nor_N", "CoF")


def title(summary):
    parts = []
    if summary.get("n_particles") is not None:
        parts.append(f"N = {summary['n_particles']}")
    if summary.get("a_cg_m") is not None:
        parts.append(f"a_CG = {summary['a_cg_m'] * 1e6:.4g} µm")
    for key, name in (("ratio_of_means_cof", "<F_fri>/<F_nor>"), ("drive_cof", "drive CoF")):
        if summary.get(key) is not None:
            ci = summary.get(key + "_ci95")
            parts.append(f"{name} = {summary[key]:.3g}" + (f" ± {ci:.2g}" if ci is not None else ""))
    return ", ".join(parts)


def friction_figure(run, out):
    """Draws the run's F_fri, F_nor and CoF against the sliding distance into `out` (PNG)."""
    series, summary = run.timeseries, run.summary
    missing = [c for c in COLUMNS if c not in series.names]
    if missing:
        raise KeyError(f"{series.path}: missing column(s) {', '.join(missing)}")
    if len(series) == 0:
        raise ValueError(f"{series.path}: no data rows")
    x_um = series["sliding_m"] * 1e6
    rows = ((series["F_fri_N"] * 1e6, "F_fri (µN)"), (series["F_nor_N"] * 1e6, "F_nor (µN)"),
            (series["CoF"], "CoF"))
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


def main(argv=None, prog="python3 -m tribosph.plot"):
    parser = argparse.ArgumentParser(prog=prog, description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path, help="output directory of `tribosph run`")
    parser.add_argument("--out", type=Path, help="PNG file (default RUN_DIR/friction.png)")
    args = parser.parse_args(argv)
    out = args.out or args.run_dir / "friction.png"
    try:
        friction_figure(Run(args.run_dir), out)
    except (OSError, KeyError, ValueError) as e:
        print(f"{parser.prog}: {e}", file=sys.stderr)
        return 2
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
