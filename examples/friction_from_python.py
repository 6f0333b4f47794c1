#!/usr/bin/python3
"""Run the paper's reference case from Python, plot F_fri against the sliding distance, change
one key (the normal load) and run again, both curves in one figure.

    export PYTHONPATH=$PWD/build/python          # after `make build`
    /usr/bin/python3 examples/friction_from_python.py [--steps N] [--out friction_two_loads.png]
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tribosph  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "configs" / "paper" / "reference-16k.toml"


def friction_curve(overrides, steps):
    """Sliding distance (µm) and F_fri (µN) of each step of one run in this process."""
    sim = tribosph.Simulation(CONFIG, {"run.steps": steps, **overrides})
    sliding, friction = [], []
    while sim.steps < sim.planned_steps:
        sim.step()
        o = sim.observables()
        sliding.append(o["sliding_m"] * 1e6)
        friction.append(o["F_fri_N"] * 1e6)
    return sliding, friction


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=354, help="steps per run (354: 10 a_CG)")
    p.add_argument("--out", type=Path, default=Path("friction_two_loads.png"))
    args = p.parse_args()
    fig, ax = plt.subplots(figsize=(8, 4))
    for load in (0.1, 0.2):  # uN: the paper's load, then twice it
        x, f = friction_curve({"load.normal_load_uN": load}, args.steps)
        ax.plot(x, f, lw=0.8, label=f"L = {load} µN")
    ax.set_xlabel("sliding distance V t (µm)")
    ax.set_ylabel("F_fri (µN)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
