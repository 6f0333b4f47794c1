#!/usr/bin/python3
"""Plot a tribosph run like Fig. 2 of the paper: the package's figure (tribosph.plot).

Usage: /usr/bin/python3 scripts/plot_friction.py RUN_DIR [--out PNG]
(the same as `python3 -m tribosph.plot RUN_DIR` with the package on PYTHONPATH).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))
from tribosph.plot import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(prog="plot_friction.py"))
