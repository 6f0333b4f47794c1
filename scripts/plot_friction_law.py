#!/usr/bin/python3
"""The friction law: figures/friction_law.png from the friction-law sweep and the reduced model.

Usage: /usr/bin/python3 scripts/plot_friction_law.py SWEEP_DIR [--out PNG]
       (SWEEP_DIR: `tribosph sweep configs/paper/sweeps/friction-law.toml --out SWEEP_DIR`, or
       results/reproduce/friction-law after `SWEEPS=friction-law make reproduce`)

Two panels against the sliding velocity V, one colour per k_x, each case from each of its starts
(model.slider_x_offset_um; the second drawn a little to the right):
- the drive CoF (the drive's work per a_CG over a_CG <F_nor>) with its 95 % interval
  (summary.json's drive_cof_ci95; hollow without one), the reduced rigid-slider model's
  (scripts/stick_slip_estimates.py point 5) as a line;
- the ratio of means <F_fri>/<F_nor> of eqs. (13)-(14) with its interval
  (ratio_of_means_cof_ci95), the reduced model's by the same estimator as a line.
The paper's CoF 0.3 is marked as a line, and its three points (Fig. 3: V = 100 m/s, k_x = 0.1,
0.2 and 1 K, gamma_dis = 1e3/s) at 100 m/s. Prints the table it draws, the headline first, each
SPH case beside the reduced model's run of the same k_x, V and gamma_dis. Exit status 2 on a
missing input.
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import stick_slip_estimates as sse  # noqa: E402
from sweep_figure import completed_runs, save, text  # noqa: E402

PAPER_COF = 0.3
PAPER_POINTS = ((0.1, 0.565), (0.2, 0.3), (1.0, 0.058))  # (k_x / K, mean CoF) at 100 m/s, Fig. 3
PAPER_V = 100.0
REDUCED_PASSAGES = 200


def sph_cases(runs):
    rows = []
    for run in runs:
        s = run.summary
        cfg = run.config
        rows.append({"kx": cfg["interface"]["kx_over_K"], "V": cfg["drive"]["velocity_m_s"],
                     "gamma": cfg["drive"]["gamma_dis_per_s"],
                     "offset": cfg["model"]["slider_x_offset_um"],
                     "ratio": s.get("ratio_of_means_cof"), "ratio_ci": s.get("ratio_of_means_cof_ci95"),
                     "drive": s.get("drive_cof"), "drive_ci": s.get("drive_cof_ci95"),
                     "blocks": s.get("blocks"), "near_zero": s.get("F_nor_near_zero"),
                     "cof": s.get("mean_cof"), "cof_ci": s.get("mean_cof_ci95"),
                     "steady": s.get("steady_energy"), "stick": s.get("stick_fraction"),
                     "window_a_cg": (s["window_end_m"] - s["window_start_m"]) / s["a_cg_m"],
                     "interface": s.get("interface_loss_per_a_cg_J"),
                     "damping": s.get("damping_loss_per_a_cg_J"),
                     "stored_fraction": s.get("stored_fraction")})
    return rows



def rel(v, ci):
    return "null" if v is None or ci is None or v == 0 else f"{100 * ci / abs(v):.0f} %"


def main():
    args, runs = completed_runs("plot_friction_law.py", __doc__.splitlines()[0],
                                "friction_law.png")
    cases = sph_cases(runs)
    model = sse.load(ROOT / "configs" / "paper" / "reference-16k.toml")
    velocities = [10 ** (e / 4) for e in range(-4, 5)]  # 0.1 ... 10 m/s
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 8))
    print("| k_x/K | V (m/s) | start (um) | drive CoF | 95 % | ratio of means | 95 % | blocks | "
          "window (a_CG) | F_nor near zero | mean CoF (15) | 95 % | steady | stick | "
          "reduced: drive CoF | reduced: ratio of means | 95 % | reduced: stick |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    offsets = sorted({c["offset"] for c in cases})
    for colour, kx in zip(("C0", "C1", "C2", "C3"), sorted({c["kx"] for c in cases})):
        mine = sorted((c for c in cases if c["kx"] == kx), key=lambda c: (c["V"], c["offset"]))
        gamma = mine[0]["gamma"]
        reduced = [sse.reduced_run(model, kx, v, gamma, REDUCED_PASSAGES) for v in velocities]
        ax1.plot(velocities, [r["drive_cof"] for r in reduced], color=colour, lw=1,
                 label=f"reduced model, k_x = {kx:g} K")
        ax2.plot(velocities, [r["ratio_of_means_cof"] for r in reduced], color=colour, lw=1,
                 label=f"reduced model, k_x = {kx:g} K")
        for c in mine:
            shift = 1.06 ** offsets.index(c["offset"])  # the second start a little to the right
            for ax, value, ci in ((ax1, "drive", "drive_ci"), (ax2, "ratio", "ratio_ci")):
                filled = c[ci] is not None
                ax.errorbar(c["V"] * shift, c[value], yerr=c[ci] if filled else None, fmt="o",
                            color=colour, mfc=colour if filled else "none", capsize=3)
            r = sse.reduced_run(model, kx, c["V"], c["gamma"], REDUCED_PASSAGES)
            print(f"| {kx:g} | {c['V']:g} | {c['offset']:g} | {text(c['drive'], '.3g')} | "
                  f"{text(c['drive_ci'], '.2g')} ({rel(c['drive'], c['drive_ci'])}) | "
                  f"{text(c['ratio'], '.3g')} | {text(c['ratio_ci'], '.2g')} "
                  f"({rel(c['ratio'], c['ratio_ci'])}) | {c['blocks']} | {c['window_a_cg']:.1f} | "
                  f"{c['near_zero']} | {text(c['cof'], '.3g')} | {text(c['cof_ci'], '.2g')} | "
                  f"{c['steady']} | {text(c['stick'], '.3f')} | {r['drive_cof']:.3g} | "
                  f"{r['ratio_of_means_cof']:.3g} | {text(r['ratio_of_means_cof_ci95'], '.2g')} | "
                  f"{r['stick_fraction']:.3f} |")
        ax1.plot([], [], "o", color=colour, label=f"SPH, k_x = {kx:g} K, γ = {gamma:g}/s")
    for kx, cof in PAPER_POINTS:
        ax1.plot(PAPER_V, cof, "*", color="grey", ms=9)
        ax1.annotate(f"k_x = {kx:g} K", (PAPER_V, cof), textcoords="offset points",
                     xytext=(-8, 4), ha="right", fontsize=7, color="grey")
    ax1.plot([], [], "*", color="grey", label="the paper, Fig. 3 (V = 100 m/s, γ = 1e3/s)")
    for ax in (ax1, ax2):
        ax.set_xscale("log")
        ax.set_xlim(0.07, 150)
        ax.axhline(PAPER_COF, color="grey", ls="--", lw=0.8)
        ax.axhline(0.0, color="black", lw=0.5)
    ax1.text(0.11, PAPER_COF, " the paper's CoF 0.3", va="bottom", color="grey")
    ax1.set_ylabel("drive CoF: W_drive / (a_CG <F_nor>), 95 %")
    ax2.set_ylabel("<F_fri>/<F_nor>, eqs. (13)-(14), 95 %")
    ax2.set_xlabel("sliding velocity V (m/s)")
    ax1.legend(fontsize=7)
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
