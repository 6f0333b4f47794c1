#!/usr/bin/python3
"""Draws figures/fig2.png ... fig5.png and dt_convergence.png from the sweeps of `make reproduce`.

Usage: /usr/bin/python3 scripts/plot_figures.py RESULTS_DIR [--out FIGURES_DIR]

RESULTS_DIR holds one directory per sweep (fig2, fig3, fig4-16k, fig4-432k, fig5-16k, fig5-432k,
dt-convergence), each with the sweep.csv that `tribosph sweep` writes and one directory per case.
A missing sweep is skipped with a note, so a partial study still draws what it has.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SYSTEMS = {3000: "16 000 particles (N_l = 3000)", 1000: "432 000 particles (N_l = 1000)"}


def read_sweep(results, name):
    path = os.path.join(results, name, "sweep.csv")
    if not os.path.isfile(path):
        print(f"plot_figures: {path} missing, skipped", file=sys.stderr)
        return []
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r["_dir"] = os.path.join(results, name, r["dir"]) if not os.path.isabs(r["dir"]) else r["dir"]
    finished = [r for r in rows if r.get("state") in ("completed", "unstable")]
    if len(finished) < len(rows):
        print(f"plot_figures: {name}: {len(rows) - len(finished)} unfinished case(s) left out",
              file=sys.stderr)
    return finished


def num(row, key):
    try:
        return float(row.get(key, "nan") or "nan")
    except ValueError:
        return math.nan


def read_series(case_dir):
    data = np.genfromtxt(os.path.join(case_dir, "timeseries.csv"), delimiter=",", names=True)
    with open(os.path.join(case_dir, "summary.json")) as f:
        summary = json.load(f)
    return data, summary


def mark_lattice(ax, a_cg_um, xmax):
    for k in range(int(xmax / a_cg_um) + 1):
        ax.axvline(k * a_cg_um, color="0.8", lw=0.6, ls=":", zorder=0)


def fig2(results, out):
    rows = read_sweep(results, "fig2")
    if not rows:
        return
    fig, axes = plt.subplots(3, len(rows), figsize=(6 * len(rows), 8), sharex="col", squeeze=False)
    for col, row in enumerate(sorted(rows, key=lambda r: -num(r, "model.n_l"))):
        data, s = read_series(row["_dir"])
        x = data["sliding_m"] * 1e6
        a = s["a_cg_m"] * 1e6
        for ax, key, label, scale in zip(axes[:, col], ["F_fri_N", "F_nor_N", "CoF"],
                                         ["F_fri (µN)", "F_nor (µN)", "CoF"], [1e6, 1e6, 1]):
            ax.plot(x, data[key] * scale, lw=0.8)
            mark_lattice(ax, a, x[-1])
            ax.set_ylabel(label)
        axes[0, col].set_title(f"{SYSTEMS.get(int(num(row, 'model.n_l')), row['case'])}\n"
                               f"mean CoF {s['mean_cof']:.3g}, period {fmt_um(s['stick_slip_period_m'])}"
                               f" (a_CG {a:.3g} µm)")
        axes[2, col].set_xlabel("sliding distance V t (µm)")
    save(fig, out, "fig2.png")


def fmt_um(v):
    return "n/a" if v is None else f"{v * 1e6:.3g} µm"


def fig3(results, out):
    rows = read_sweep(results, "fig3")
    if not rows:
        return
    fig, axes = plt.subplots(len(rows), 1, figsize=(8, 2.6 * len(rows)), sharex=True, squeeze=False)
    for ax, row in zip(axes[:, 0], sorted(rows, key=lambda r: -num(r, "interface.kx_over_K"))):
        data, s = read_series(row["_dir"])
        x = data["sliding_m"] * 1e6
        ax.plot(x, data["CoF"], lw=0.8)
        mark_lattice(ax, s["a_cg_m"] * 1e6, x[-1])
        ax.set_ylabel("CoF")
        ax.set_title(f"k_x = {num(row, 'interface.kx_over_K'):g} K: mean CoF {s['mean_cof']:.3g}, "
                     f"ratio of means {s['ratio_of_means_cof']:.3g}, amplitude {s['cof_amplitude']:.3g}",
                     fontsize=9)
    axes[-1, 0].set_xlabel("sliding distance V t (µm)")
    save(fig, out, "fig3.png")


def measure_plot(ax, rows, xkey, label, marker):
    rows = sorted(rows, key=lambda r: num(r, xkey))
    x = [num(r, xkey) for r in rows]
    for key, style, name in [("mean_cof", "-", "mean CoF"), ("ratio_of_means_cof", "--", "⟨F_fri⟩/⟨F_nor⟩"),
                             ("mean_abs_cof", ":", "mean |CoF|")]:
        ax.plot(x, [num(r, key) for r in rows], style, marker=marker, label=f"{label}: {name}")
    amp = np.array([num(r, "cof_amplitude") for r in rows])
    mean = np.array([num(r, "mean_cof") for r in rows])
    ax.fill_between(x, mean - amp, mean + amp, alpha=0.12)


def fig4(results, out):
    fig, ax = plt.subplots(figsize=(7, 5))
    drawn = False
    for name, marker, label in [("fig4-16k", "o", "16 000"), ("fig4-432k", "s", "432 000")]:
        rows = read_sweep(results, name)
        if rows:
            measure_plot(ax, rows, "interface.kz_over_kx", label, marker)
            drawn = True
    if not drawn:
        plt.close(fig)
        return
    ax.set_xlabel("k_z / k_x  (k_y = k_z, k_x = 0.2 K, L = 0.1 µN)")
    ax.set_ylabel("friction coefficient (band: ± CoF amplitude)")
    ax.axhspan(0.15, 0.40, color="tab:green", alpha=0.08, label="experiment 0.15-0.40 [27]")
    ax.legend(fontsize=8)
    save(fig, out, "fig4.png")


def fig5(results, out):
    fig, ax = plt.subplots(figsize=(7, 5))
    drawn = False
    for name, marker, label in [("fig5-16k", "o", "16 000"), ("fig5-432k", "s", "432 000")]:
        rows = read_sweep(results, name)
        for ratio in sorted({num(r, "interface.kz_over_kx") for r in rows}, reverse=True):
            subset = [r for r in rows if num(r, "interface.kz_over_kx") == ratio]
            subset.sort(key=lambda r: num(r, "load.normal_load_uN"))
            ax.plot([num(r, "load.normal_load_uN") for r in subset], [num(r, "mean_cof") for r in subset],
                    marker=marker, label=f"{label}, k_z/k_x = {ratio:g}")
            drawn = True
    if not drawn:
        plt.close(fig)
        return
    ax.set_xscale("log")
    ax.set_xlabel("normal load L (µN)")
    ax.set_ylabel("mean CoF")
    ax.legend(fontsize=8)
    save(fig, out, "fig5.png")


def dt_convergence(results, out):
    rows = read_sweep(results, "dt-convergence")
    if not rows:
        return
    rows.sort(key=lambda r: num(r, "courant"))
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    c = np.array([num(r, "courant") for r in rows])
    stable = np.array([r.get("state") == "completed" for r in rows])
    panels = [("mean_cof", "mean CoF"), ("cof_amplitude", "CoF amplitude"),
              ("period_over_a_cg", "period / a_CG"), ("energy_balance_error", "energy balance error")]
    for ax, (key, label) in zip(axes.flat, panels):
        y = np.array([num(r, key) for r in rows])
        ax.plot(c[stable], y[stable], "o-", label="completed")
        shown = ~stable & np.isfinite(y)
        if shown.any():
            ax.plot(c[shown], y[shown], "rx", ms=9, label="unstable (value up to the stop)")
        ax.set_ylabel(label)
        if key == "energy_balance_error":
            ax.set_yscale("log")
        ax.axvline(0.713, color="0.6", ls=":", lw=0.8)
    for r in rows:
        if r.get("state") != "completed":
            axes[0, 0].annotate(f"{int(num(r, 'steps'))} steps", (num(r, "courant"), num(r, "mean_cof")),
                                fontsize=7, textcoords="offset points", xytext=(4, 4))
    axes[0, 0].legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("Courant number c_shear dt / h0  (dotted: the paper's 285 ps)")
    save(fig, out, "dt_convergence.png")


def save(fig, out, name):
    fig.tight_layout()
    path = os.path.join(out, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results")
    p.add_argument("--out", default="figures")
    args = p.parse_args()
    if not os.path.isdir(args.results):
        print(f"plot_figures: {args.results}: not a directory", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    for draw in (fig2, fig3, fig4, fig5, dt_convergence):
        draw(args.results, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
