"""tribosph.Simulation: the engine in this process gives the CLI's time series bit for bit at
the same thread count, bad input raises ConfigError with the CLI's message, checkpoints
continue exactly, and run(out) writes what `tribosph run` writes."""
import json

import numpy as np
import pytest

import tribosph
from conftest import REFERENCE, tribosph as cli

COLUMNS = ["time_s", "sliding_m", "F_fri_N", "F_nor_N", "CoF", "F_fri_spring_N",
           "F_fri_interface_N", "F_nor_spring_N", "F_nor_interface_N", "bottom_vx_m_s",
           "contacts", "E_kin_J", "E_int_J", "E_spring_J", "W_drive_J", "W_dissipation_J",
           "W_load_J", "W_interface_J", "Q_viscosity_J"]


def test_first_50_rows_equal_the_cli_bit_for_bit(tmp_path):
    cli("run", REFERENCE, "--out", tmp_path / "cli", "--quiet", "--set", "run.steps=50",
        "--set", "run.threads=1")
    rows = tribosph.load_run(tmp_path / "cli").timeseries
    sim = tribosph.Simulation(REFERENCE, {"run.steps": 50, "run.threads": 1})
    assert sim.planned_steps == 50
    for n in range(51):
        o = sim.observables()
        for c in COLUMNS:
            assert o[c] == rows[c][n], f"row {n}, {c}: {o[c]!r} vs {rows[c][n]!r}"
        if n < 50:
            sim.step()
    assert sim.steps == 50


def test_mixed_precision_gives_the_cli_rows_bit_for_bit(tmp_path):
    cli("run", REFERENCE, "--out", tmp_path / "cli", "--quiet", "--set", "run.steps=20",
        "--set", "run.threads=1", "--set", 'run.precision="mixed"')
    rows = tribosph.load_run(tmp_path / "cli").timeseries
    sim = tribosph.Simulation(REFERENCE, {"run.steps": 20, "run.threads": 1,
                                          "run.precision": "mixed"})
    sim.step(20)
    o = sim.observables()
    for c in COLUMNS:
        assert o[c] == rows[c][20], f"{c}: {o[c]!r} vs {rows[c][20]!r}"
    double = tribosph.Simulation(REFERENCE, {"run.steps": 20, "run.threads": 1})
    double.step(20)
    assert double.observables()["F_fri_spring_N"] != o["F_fri_spring_N"]  # it ran in single


def test_bad_input_raises_config_error_with_the_cli_message(tmp_path):
    r = cli("run", REFERENCE, "--out", tmp_path / "x", "--set", "sph.etaa=1.3", check=False)
    assert r.returncode == 2
    with pytest.raises(tribosph.ConfigError) as e:
        tribosph.Simulation(REFERENCE, {"sph.etaa": 1.3})
    assert str(e.value) in r.stderr
    assert "did you mean 'sph.eta'" in str(e.value)
    with pytest.raises(tribosph.ConfigError):
        tribosph.Simulation(REFERENCE, {"model.n_l": 1600})


def test_fields_are_read_only_views_that_follow_the_state():
    sim = tribosph.Simulation(REFERENCE, {"run.steps": 5, "run.threads": 1})
    x = sim.field("x")
    assert x.shape == (16000,) and not x.flags.writeable
    before = x.copy()
    sim.step(3)
    assert not np.array_equal(x, before)  # the view sees the new positions
    body = sim.field("body")
    assert int(body.sum()) == 4000  # the slider's particles
    assert sim.field("gid")[-1] == 15999
    with pytest.raises(KeyError):
        sim.field("no_such_field")


def test_a_checkpoint_continues_bit_for_bit(tmp_path):
    a = tribosph.Simulation(REFERENCE, {"run.threads": 1, "neighbors.skin_h": 1e-8})
    a.step(10)
    a.write_checkpoint(tmp_path / "c.h5")
    a.step(10)
    b = tribosph.Simulation(REFERENCE, {"run.threads": 1, "neighbors.skin_h": 1e-8})
    b.restore_checkpoint(tmp_path / "c.h5")
    assert b.steps == 10
    b.step(10)
    assert a.observables() == b.observables()
    assert np.array_equal(a.field("u"), b.field("u"))


def test_run_into_a_directory_is_tribosph_run(tmp_path):
    sets = {"run.steps": 8, "run.threads": 1}
    sim = tribosph.Simulation(REFERENCE, sets)
    assert sim.run(tmp_path / "py") == 0
    assert sim.steps == 8
    cli("run", REFERENCE, "--out", tmp_path / "cli", "--quiet", "--set", "run.steps=8",
        "--set", "run.threads=1")
    assert (tmp_path / "py" / "timeseries.csv").read_text() == \
        (tmp_path / "cli" / "timeseries.csv").read_text()
    py, c = (json.loads((tmp_path / d / "summary.json").read_text()) for d in ("py", "cli"))
    assert py["mean_F_fri_N"] == c["mean_F_fri_N"]
    assert sim.observables()["F_fri_N"] == tribosph.load_run(tmp_path / "cli").timeseries["F_fri_N"][-1]
    with pytest.raises(ValueError):
        sim.run(tmp_path / "again")  # not at step 0


def test_the_example_runs(tmp_path):
    import subprocess
    import sys
    from conftest import SOURCE
    out = tmp_path / "two.png"
    r = subprocess.run([sys.executable, str(SOURCE / "examples" / "friction_from_python.py"),
                        "--steps", "5", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 1000
