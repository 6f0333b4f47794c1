"""What the sweep figures share: their command line, the sweep's completed runs, table cells."""
import argparse
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
import tribosph  # noqa: E402


def completed_runs(prog, description, default_png):
    """Parse SWEEP_DIR [--out PNG]; return (args, the sweep's completed runs). Exit status 2 on a
    directory that is not a sweep or one without a completed case."""
    p = argparse.ArgumentParser(prog=prog, description=description)
    p.add_argument("sweep_dir", type=Path)
    p.add_argument("--out", type=Path, default=ROOT / "figures" / default_png)
    args = p.parse_args()
    try:
        sweep = tribosph.load_sweep(args.sweep_dir)
    except FileNotFoundError as e:
        sys.exit(print(f"{prog}: {e}", file=sys.stderr) or 2)
    runs = [r for r in sweep.runs if r is not None and r.summary.get("state") == "completed"]
    if not runs:
        sys.exit(print(f"{prog}: {args.sweep_dir}: no completed case", file=sys.stderr) or 2)
    return args, runs


def save(fig, out):
    """Lays the figure out and writes it to `out` (its folder made), saying so."""
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")


def text(v, spec):
    """A table cell: "null" for a missing or NaN value."""
    return "null" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)
