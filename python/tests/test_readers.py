"""tribosph.load_run / load_sweep on runs of the CLI: the arrays with their units."""
import math

import numpy as np

import tribosph
from conftest import REFERENCE, tribosph as cli


def test_time_series_summary_and_config(short_run):
    run = tribosph.load_run(short_run)
    ts = run.timeseries
    assert len(ts) == 21  # steps 0 .. 20
    assert list(ts["step"]) == list(range(21))
    assert ts.units["F_fri_N"] == "N" and ts.units["bottom_vx_m_s"] == "m/s"
    assert ts.units["CoF"] == "" and ts.units["E_kin_J"] == "J" and ts.units["time_s"] == "s"
    # The CSV's 17 significant digits read back exactly.
    first = open(short_run / "timeseries.csv").read().splitlines()[2].split(",")
    assert ts["F_fri_N"][1] == float(first[3])
    assert run.summary["steps"] == 20 and run.summary["state"] == "completed"
    assert run.units["mean_F_fri_N"] == "N" and run.units["stick_slip_period_m"] == "m"
    assert run.config["model"]["n_l"] == 3000
    assert run.config["run"]["steps"] == 20


def test_snapshots_and_checkpoint(short_run):
    run = tribosph.load_run(short_run)
    snaps = run.snapshots
    assert [s.step for s in snaps] == [0, 10, 20]
    assert snaps[-1].n_particles == 16000
    pos = snaps[-1]["position_m"]
    assert pos.shape == (16000, 3)
    assert tribosph.unit_of("position_m") == "m"
    assert tribosph.unit_of("density_kg_m3") == "kg/m^3"
    with run.checkpoint() as h5:
        assert int(h5.attrs["step"]) == 20
        x = h5["state/x"][()]
    # The checkpoint's x by global id; the snapshot's rows are by global id too.
    assert np.array_equal(x, pos[:, 0])


def test_sweep_table_and_its_runs(tmp_path):
    sweep = tmp_path / "two.toml"
    sweep.write_text(f'base = "{REFERENCE}"\n[set]\n"run.steps" = 3\n"run.threads" = 1\n'
                     '[grid]\n"load.normal_load_uN" = [0.1, 0.2]\n')
    cli("sweep", sweep, "--out", tmp_path / "out", "--quiet")
    s = tribosph.load_sweep(tmp_path / "out")
    assert len(s) == 2
    assert list(s.column("load.normal_load_uN")) == [0.1, 0.2]
    runs = s.runs
    assert [len(r.timeseries) for r in runs] == [4, 4]
    assert math.isclose(runs[1].config["load"]["normal_load_uN"], 0.2)
    # A case that has not run is None.
    (tmp_path / "out" / s.rows[1]["dir"] / "timeseries.csv").unlink()
    assert tribosph.load_sweep(tmp_path / "out").runs[1] is None


def test_a_missing_run_says_what_is_missing(tmp_path):
    try:
        tribosph.load_run(tmp_path)
    except FileNotFoundError as e:
        assert "timeseries.csv" in str(e)
    else:
        raise AssertionError("no error")
