#!/usr/bin/python3
"""Draws figures/fig2.png ... fig5.png, dt_convergence.png and stick_slip_map.png from the sweeps
of `make reproduce`.

Usage: /usr/bin/python3 scripts/plot_figures.py RESULTS_DIR [--out FIGURES_DIR]

RESULTS_DIR holds one directory per sweep (fig2, fig3, fig4-16k, fig4-432k, fig5-16k, fig5-432k,
dt-convergence, stick-slip-map), each with the sweep.csv that `tribosph sweep` writes and one
directory per case. A missing sweep is skipped with a note, so a partial study still draws what
it has.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import stick_slip_estimates  # noqa: E402
import tribosph  # noqa: E402

SYSTEMS = {3000: "16 000 particles (N_l = 3000)", 1000: "432 000 particles (N_l = 1000)",
           500: "3 456 000 particles (N_l = 500)"}


def read_sweep(results, name):
    path = os.path.join(results, name, "sweep.csv")
    if not os.path.isfile(path):
        print(f"plot_figures: {path} missing, skipped", file=sys.stderr)
        return []
    rows = tribosph.load_sweep(os.path.join(results, name)).rows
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
    run = tribosph.load_run(case_dir)
    return run.timeseries, run.summary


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
    panels = [("mean_abs_cof", "mean |CoF|"), ("cof_amplitude", "CoF amplitude"),
              ("period_over_a_cg", "period / a_CG"), ("energy_balance_error", "energy balance error")]
    schemes = sorted({r.get("run.integrator", "kdk") for r in rows})
    for scheme, marker in zip(schemes, ["o-", "s--"]):
        subset = [r for r in rows if r.get("run.integrator", "kdk") == scheme]
        c = np.array([num(r, "courant") for r in subset])
        stable = np.array([r.get("state") == "completed" for r in subset])
        for ax, (key, label) in zip(axes.flat, panels):
            y = np.array([num(r, key) for r in subset])
            ax.plot(c[stable], y[stable], marker, label=f"{scheme}: completed")
            shown = ~stable & np.isfinite(y)
            if shown.any():
                ax.plot(c[shown], y[shown], "x", ms=9, label=f"{scheme}: unstable (up to the stop)")
            ax.set_ylabel(label)
            if key == "energy_balance_error":
                ax.set_yscale("log")
        for r in subset:
            if r.get("state") != "completed" and np.isfinite(num(r, "mean_abs_cof")):
                axes[0, 0].annotate(f"{int(num(r, 'steps'))} steps",
                                    (num(r, "courant"), num(r, "mean_abs_cof")),
                                    fontsize=7, textcoords="offset points", xytext=(4, 4))
    for ax in axes.flat:
        ax.axvline(0.824, color="0.6", ls=":", lw=0.8)
    axes[0, 0].legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("Courant number c_L dt / h0  (dotted: the paper's 285 ps)")
    save(fig, out, "dt_convergence.png")


STARTS = [("drive", "slider started at V"), ("rest", "slider started at rest, anchors ramped")]


def stick_slip_map(results, out):
    """Velocity x stiffness for each start, coloured by the stick fraction, the mean CoF written
    at each case, the estimates of scripts/stick_slip_estimates.py as lines, the paper's point."""
    rows = read_sweep(results, "stick-slip-map")
    if not rows:
        return
    model = stick_slip_estimates.load(os.path.join(rows[0]["_dir"], "config.toml"))
    ks = np.geomspace(0.05, 2e4, 60)
    lines = model.summary(ks)
    v_ke = np.array([c["v_ke_m_s"] for c in lines["cases"]])
    v_ke_one = np.array([c["v_ke_one_particle_m_s"] for c in lines["cases"]])
    k_eta = lines["eta_boundary_kx_over_K"]
    v_lo = 0.1
    fig, axes = plt.subplots(1, 2, figsize=(13, 7), sharey=True, layout="constrained")
    for ax, (start, title) in zip(axes, STARTS):
        subset = [r for r in rows if r.get("drive.slider_initial_velocity") == start]
        k = np.array([num(r, "interface.kx_over_K") for r in subset])
        v = np.array([num(r, "drive.velocity_m_s") for r in subset])
        f = np.array([num(r, "stick_fraction") for r in subset])
        done = np.array([r.get("state") == "completed" for r in subset], dtype=bool)
        sc = ax.scatter(k[done], v[done], c=f[done], cmap="viridis_r", vmin=0, vmax=1, s=520,
                        marker="s", edgecolors="0.3", zorder=3)
        if (~done).any():
            ax.scatter(k[~done], v[~done], marker="x", s=120, c="tab:red", zorder=4,
                       label="unstable")
        for r, kk, vv, ok in zip(subset, k, v, done):
            if ok:
                ax.annotate(f"{num(r, 'mean_cof'):.2g}", (kk, vv), fontsize=6, ha="center",
                            va="center", color="w" if num(r, "stick_fraction") > 0.5 else "k",
                            zorder=5)
        ax.plot(ks, v_ke, "k-", lw=1.2, label="V_KE: slider's KE = the barriers of eq. (12)")
        ax.plot(ks, v_ke_one, color="0.5", ls=":", lw=1.0,
                label="the same for one particle's KE alone")
        if k_eta:  # the quasi-static criterion: only where the drive is slower than a passage
            ax.vlines(k_eta, v_lo, lines["v_resp_m_s"], color="tab:purple", ls="--", lw=1.2,
                      label=f"PT parameter = 1 (k_x = {k_eta:.3g} K), below V_resp")
        ax.axhline(lines["v_resp_m_s"], color="tab:orange", ls=":", lw=1.4,
                   label=f"V_resp: a_CG/V = 2π sqrt(M_CG/K) ({lines['v_resp_m_s']:.2g} m/s)")
        if start == "rest":
            ax.axhline(lines["v_fit_m_s"], color="tab:brown", ls="-.", lw=1.0,
                       label=f"ramp fits on the substrate below {lines['v_fit_m_s']:.3g} m/s")
        ax.plot([0.2], [100.0], marker="o", ms=30, mfc="none", mec="tab:red", mew=1.5, ls="",
                zorder=6, label="the paper's V = 100 m/s, k_x = 0.2 K")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(0.05, 2e4)
        ax.set_ylim(v_lo, 300)
        ax.set_xlabel("k_x / K  (k_y = k_z = 0.1 k_x)")
        ax.set_title(f"{title}\n(colour: stick fraction, number: mean CoF)", fontsize=10)
        ax.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2,
                  markerscale=0.5)
    axes[0].set_ylabel("sliding velocity V (m/s)")
    fig.colorbar(sc, ax=axes, label="stick fraction (lowest layer below V/2)", shrink=0.9)
    save(fig, out, "stick_slip_map.png", tight=False)


def save(fig, out, name, tight=True):
    if tight:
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
    for draw in (fig2, fig3, fig4, fig5, dt_convergence, stick_slip_map):
        draw(args.results, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
