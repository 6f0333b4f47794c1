"""The engine: tribosph.Simulation, the C++ Simulation that `tribosph run` steps."""
from pathlib import Path

from . import _core

ConfigError = _core.ConfigError

FIELDS = ("x", "y", "z", "vx", "vy", "vz", "rho", "u", "sxx", "syy", "szz", "sxy", "sxz", "syz",
          "gid", "mass", "body", "layer", "fixed")


def _toml_value(v):
    """A Python value as the TOML value of a --set override."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {v!r} as a TOML value")


class Simulation:
    """One simulation in this process: Simulation(config_path, overrides={"run.steps": 50}).

    overrides are the CLI's --set section.key=value with Python values (bool, int, float, str,
    lists of them), written as TOML: {"run.dt_ps": "auto", "run.steps": 50}. Bad input raises
    tribosph.ConfigError with the CLI's message. Threads: run.threads (0 = all cores).
    """

    def __init__(self, config, overrides=None):
        sets = [f"{k}={_toml_value(v)}" for k, v in (overrides or {}).items()]
        self._engine = _core.Engine(Path(config), sets)

    def step(self, n=1):
        """Advance n steps (the GIL released)."""
        self._engine.step(int(n))

    def run(self, out=None, force=False, quiet=True):
        """Step to the configured length (run.steps or run.sliding_um). With `out`: run the
        configuration from step 0 into that directory exactly as `tribosph run CONFIG --out
        OUT` would (every output file), end in its final state, and return the exit status."""
        return self._engine.run(None if out is None else Path(out), force, quiet)

    def observables(self):
        """Eqs. (13)-(15), the energies and the cumulative works of the current state, by the
        time series' column names (units in the names)."""
        return self._engine.observables()

    def field(self, name):
        """A read-only numpy view of a per-particle array: x y z vx vy vz rho u sxx syy szz sxy
        sxz syz (SI units), gid, mass, body (0 substrate, 1 slider), layer, fixed. Valid while
        this Simulation lives; it changes as it steps."""
        return self._engine.field(name)

    def write_checkpoint(self, path):
        """A checkpoint file that `restore_checkpoint` (or `tribosph run --restart` in a run
        directory) continues bit for bit."""
        self._engine.write_checkpoint(Path(path))

    def restore_checkpoint(self, path):
        self._engine.restore_checkpoint(Path(path))

    @property
    def time(self):
        return self._engine.time

    @property
    def steps(self):
        return self._engine.steps

    @property
    def planned_steps(self):
        """The steps of the configured run length."""
        return self._engine.planned_steps

    @property
    def dt(self):
        return self._engine.dt

    @property
    def config_toml(self):
        """The effective configuration, every key filled in."""
        return self._engine.config_toml
