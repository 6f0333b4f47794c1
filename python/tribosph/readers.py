"""Readers of tribosph's outputs with their units (README "Outputs of run", "Sweeps").

Every column and dataset name carries its unit as a suffix (SPEC §9): `F_fri_N` is in N,
`bottom_vx_m_s` in m/s, `density_kg_m3` in kg/m^3; unit_of() reads it off the name.
"""
import csv
import json
import tomllib
from pathlib import Path

import numpy as np

# Name suffixes and their units, longest first so that "_m_s" wins over "_s".
_SUFFIXES = [
    ("_kg_m3", "kg/m^3"), ("_J_kg", "J/kg"), ("_m_s", "m/s"), ("_N_m", "N/m"), ("_per_s", "1/s"),
    ("_per_a_cg_J", "J"), ("_ci95_J", "J"), ("_ci95_N", "N"), ("_uN", "uN"), ("_um", "um"),
    ("_ns", "ns"), ("_ps", "ps"), ("_GPa", "GPa"), ("_Pa", "Pa"), ("_kg", "kg"), ("_J", "J"),
    ("_N", "N"), ("_W", "W"), ("_m", "m"), ("_s", "s"),
]
_DIMENSIONLESS = {"CoF", "step", "contacts", "body", "layer", "fixed", "image_count"}


def unit_of(name):
    """The unit a tribosph name carries ("" for a dimensionless or unitless one)."""
    if name in _DIMENSIONLESS:
        return ""
    for suffix, unit in _SUFFIXES:
        if name.endswith(suffix):
            return unit
    return ""


class TimeSeries:
    """DIR/timeseries.csv: a numpy structured array (one field per column) with .units."""

    def __init__(self, path):
        path = Path(path)
        with open(path, newline="") as f:
            header = next(csv.reader(f))
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        if data.size and data.shape[1] != len(header):
            raise ValueError(f"{path}: {data.shape[1]} values per row, {len(header)} columns")
        dtype = [(n, np.int64 if n in ("step", "contacts") else np.float64) for n in header]
        self.data = np.empty(len(data), dtype=dtype)
        for i, n in enumerate(header):
            self.data[n] = data[:, i] if len(data) else []
        self.names = header
        self.units = {n: unit_of(n) for n in header}
        self.path = path

    def __getitem__(self, name):
        return self.data[name]

    def __len__(self):
        return len(self.data)

    def to_pandas(self):
        """A pandas DataFrame (pandas is optional: Debian's python3-pandas)."""
        import pandas as pd
        return pd.DataFrame(self.data)


class Run:
    """One run directory of `tribosph run`: its time series, summary, effective configuration,
    snapshots and checkpoint. Everything is read when first asked for."""

    def __init__(self, directory):
        self.dir = Path(directory)
        if not (self.dir / "timeseries.csv").is_file():
            raise FileNotFoundError(f"{self.dir / 'timeseries.csv'}: no such file "
                                    f"(is {self.dir} a tribosph run directory?)")
        self._timeseries = None

    @property
    def timeseries(self):
        if self._timeseries is None:
            self._timeseries = TimeSeries(self.dir / "timeseries.csv")
        return self._timeseries

    @property
    def units(self):
        """Units of the time-series columns and of the summary's fields, by name."""
        units = {k: unit_of(k) for k in self.summary}
        units.update(self.timeseries.units)
        return units

    @property
    def summary(self):
        path = self.dir / "summary.json"
        return json.loads(path.read_text()) if path.is_file() else {}

    @property
    def config(self):
        """The effective configuration (DIR/config.toml) as nested dicts."""
        with open(self.dir / "config.toml", "rb") as f:
            return tomllib.load(f)

    @property
    def snapshots(self):
        """The snapshot files (DIR/snapshots/snapshot_*.h5) in step order, each a Snapshot."""
        return [Snapshot(p) for p in sorted((self.dir / "snapshots").glob("snapshot_*.h5"))]

    def checkpoint(self):
        """DIR/checkpoint.h5 opened read-only with h5py (groups state, rates, tags, neighbors)."""
        import h5py
        return h5py.File(self.dir / "checkpoint.h5", "r")

    def __repr__(self):
        return f"tribosph.Run({str(self.dir)!r})"


class Snapshot:
    """One snapshot file: attributes step, time_s, n_particles; arrays read on demand
    (snapshot["position_m"]) with h5py, the unit by unit_of(name)."""

    def __init__(self, path):
        self.path = Path(path)
        import h5py
        with h5py.File(self.path, "r") as f:
            self.step = int(f.attrs["step"])
            self.time_s = float(f.attrs["time_s"])
            self.n_particles = int(f.attrs["n_particles"])
            self.names = list(f.keys())

    def __getitem__(self, name):
        import h5py
        with h5py.File(self.path, "r") as f:
            return f[name][()]

    def __repr__(self):
        return f"tribosph.Snapshot({str(self.path)!r}, step={self.step})"


class Sweep:
    """A sweep directory of `tribosph sweep`: its table (sweep.csv, one row per case) and each
    case's Run."""

    def __init__(self, directory):
        self.dir = Path(directory)
        path = self.dir / "sweep.csv"
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such file (is {self.dir} a sweep directory?)")
        with open(path, newline="") as f:
            self.rows = list(csv.DictReader(f))
        self.names = list(self.rows[0].keys()) if self.rows else []

    def column(self, name):
        """One column as floats (NaN where empty), or as strings when not numeric."""
        values = [r[name] for r in self.rows]
        try:
            return np.array([float(v) if v != "" else np.nan for v in values])
        except ValueError:
            return np.array(values)

    @property
    def runs(self):
        """Each case's Run, in table order; None for a case that has not run (yet)."""
        return [Run(self.dir / r["dir"]) if (self.dir / r["dir"] / "timeseries.csv").is_file()
                else None for r in self.rows]

    def __len__(self):
        return len(self.rows)


def load_run(directory):
    """The run in `directory` (see Run)."""
    return Run(directory)


def load_sweep(directory):
    """The sweep in `directory` (see Sweep)."""
    return Sweep(directory)
