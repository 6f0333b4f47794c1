"""Fixtures of the Python package's tests (run by ctest as python.package: PYTHONPATH is
build/python, TRIBOSPH_BINARY the CLI, TRIBOSPH_SOURCE_DIR the checkout)."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("TRIBOSPH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = Path(os.environ.get("TRIBOSPH_BINARY", SOURCE / "build" / "tribosph"))
REFERENCE = SOURCE / "configs" / "paper" / "reference-16k.toml"


def tribosph(*args, check=True):
    """Runs the CLI; returns the CompletedProcess (stdout, stderr as text)."""
    r = subprocess.run([str(BINARY), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"tribosph {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
    return r


@pytest.fixture(scope="session")
def short_run(tmp_path_factory):
    """The reference case, 20 steps on one thread, snapshots every 10 steps."""
    out = tmp_path_factory.mktemp("runs") / "short"
    tribosph("run", REFERENCE, "--out", out, "--quiet", "--set", "run.steps=20",
             "--set", "run.threads=1", "--set", "run.snapshot_every=10")
    return out
