"""tribosph from Python: read runs and sweeps with their units, draw the figures, and drive the
engine (the C++ Simulation of `tribosph run`) in this process.

    import tribosph
    run = tribosph.load_run("results/reference-16k")
    run.timeseries["F_fri_N"], run.units["F_fri_N"]        # numpy array, "N"
    sim = tribosph.Simulation("configs/paper/reference-16k.toml", {"run.steps": 50})
    sim.step(10); sim.observables()["CoF"]; sim.field("x")  # read-only numpy views

After `make build`: `export PYTHONPATH=$PWD/build/python` (README "Python").
"""
from .readers import Run, Sweep, TimeSeries, load_run, load_sweep, unit_of

try:
    from .engine import ConfigError, Simulation
except ImportError as _missing:  # the package without its built engine module
    _reason = str(_missing)

    class Simulation:  # noqa: D101 - a stand-in that says why
        def __init__(self, *args, **kwargs):
            raise ImportError(f"tribosph.Simulation needs the engine module tribosph._core "
                              f"(build it with `make build`): {_reason}")

    class ConfigError(ValueError):
        """Bad input (the engine module is not built)."""

__all__ = ["ConfigError", "Run", "Simulation", "Sweep", "TimeSeries", "load_run", "load_sweep",
           "unit_of"]
