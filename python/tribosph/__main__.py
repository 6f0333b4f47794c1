"""`python3 -m tribosph RUN_DIR`: the same as `python3 -m tribosph.plot RUN_DIR`."""
import sys

from .plot import main

sys.exit(main(prog="python3 -m tribosph"))
