#!/usr/bin/python3
"""Structural lubricity: figures/lubricity.png from the lubricity sweep and the reduced model.

Usage: /usr/bin/python3 scripts/plot_lubricity.py SWEEP_DIR [--out PNG]
       (SWEEP_DIR: `tribosph sweep configs/paper/sweeps/lubricity.toml --out SWEEP_DIR`)

Two panels, against the angle of the slider's lattice (slider.lattice_angle_deg) and against the
ratio of the two a_CG (slider.n_l over the substrate's):
- the SPH drive CoF (the drive's work per a_CG over a_CG <F_nor>) with its 95 % interval
  (summary.json's drive_cof_ci95; hollow without one), on a log scale of its magnitude, and the
  reduced rigid-slider model's drive CoF (scripts/stick_slip_estimates.py, its lubricity mode:
  the corrugation of the whole turned or mismatched layer) as a line (over the angle at the
  SPH cases' angles and those of REDUCED_LINE_ANGLES); an interval that holds zero reaches
  down to the figure's floor, FLOOR;
- the same for the ratio of means <F_fri>/<F_nor> of eqs. (13)-(14) (negative: eq. (13) counts the
  lowest layer, which the layers above push).
Prints the table it draws, each SPH case beside the reduced model's. Exit status 2 on a missing
input.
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

REDUCED_PASSAGES = 200
REDUCED_LINE_ANGLES = (0.5, 0.75, 1.25, 1.75, 2.5, 4.0, 7.0, 15.0, 30.0, 45.0)
FLOOR = 1e-7  # the figure's lowest value: smaller magnitudes and intervals holding 0 end there


def sph_cases(runs):
    rows = []
    for run in runs:
        s, cfg = run.summary, run.config
        slider, substrate = cfg.get("slider", {}), cfg.get("substrate", {})
        n_sub = substrate.get("n_l", 0) or cfg["model"]["n_l"]
        n_sl = slider.get("n_l", 0) or cfg["model"]["n_l"]
        rows.append({"angle": slider.get("lattice_angle_deg", 0.0), "n_l": n_sl,
                     "ratio": n_sl / n_sub, "slider_um": cfg["model"]["slider_um"],
                     "kx": cfg["interface"]["kx_over_K"], "V": cfg["drive"]["velocity_m_s"],
                     "gamma": cfg["drive"]["gamma_dis_per_s"],
                     "drive": s.get("drive_cof"), "drive_ci": s.get("drive_cof_ci95"),
                     "ratio_of_means": s.get("ratio_of_means_cof"),
                     "ratio_ci": s.get("ratio_of_means_cof_ci95"), "blocks": s.get("blocks"),
                     "stick": s.get("stick_fraction"), "steady": s.get("steady_energy"),
                     "energy_error": s.get("energy_balance_error"), "config": cfg})
    return rows


def reduced(case):
    """The reduced model of the SPH case's own configuration (its config.toml)."""
    return sse.lubricity_case(case["config"], case["angle"], None, None, case["kx"], case["V"],
                              case["gamma"], REDUCED_PASSAGES)



def main():
    args, runs = completed_runs("plot_lubricity.py", __doc__.splitlines()[0], "lubricity.png")
    cases = sph_cases(runs)
    print("| angle (deg) | a_CG slider / substrate | drive CoF | 95 % | ratio of means | 95 % | "
          "blocks | stick fraction | energy error | reduced: drive CoF | reduced: ratio of means | "
          "reduced: stick |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c in cases:
        c["reduced"] = reduced(c)
        r = c["reduced"]
        print(f"| {c['angle']:g} | {c['ratio']:.4g} | {text(c['drive'], '.3g')} | "
              f"{text(c['drive_ci'], '.2g')} | {text(c['ratio_of_means'], '.3g')} | "
              f"{text(c['ratio_ci'], '.2g')} | {c['blocks']} | {text(c['stick'], '.3f')} | "
              f"{text(c['energy_error'], '.1e')} | {r['drive_cof']:.3g} | "
              f"{r['ratio_of_means_cof']:.3g} | {r['stick_fraction']:.3f} |")
    turned = sorted((c for c in cases if c["ratio"] == 1.0), key=lambda c: c["angle"])
    spaced = sorted((c for c in cases if c["angle"] == 0.0), key=lambda c: c["ratio"])
    # The reduced model's line over the angle: the SPH cases' angles and those between them.
    line_angles = sorted({c["angle"] for c in turned} | set(REDUCED_LINE_ANGLES))
    line = [(a, sse.lubricity_case(turned[0]["config"], a, None, None, turned[0]["kx"],
                                   turned[0]["V"], turned[0]["gamma"], REDUCED_PASSAGES))
            for a in line_angles] if turned else []
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharey="row")
    for col, (group, key, label) in enumerate(
            [(turned, "angle", "lattice angle of the slider (deg)"),
             (spaced, "ratio", "a_CG(slider) / a_CG(substrate)")]):
        for row, (value, ci, name) in enumerate(
                [("drive", "drive_ci", "drive CoF"), ("ratio_of_means", "ratio_ci",
                                                      "-<F_fri>/<F_nor>, eqs. (13)-(14)")]):
            ax = axes[row][col]
            sign = 1.0 if value == "drive" else -1.0
            reduced_key = "drive_cof" if value == "drive" else "ratio_of_means_cof"
            points = line if col == 0 else [(c[key], c["reduced"]) for c in group]
            ax.plot([x for x, _ in points], [max(sign * r[reduced_key], FLOOR) for _, r in points],
                    "-", color="grey", lw=1, label="reduced rigid-slider model")
            for c in group:
                v = c[value]
                if v is None:
                    continue
                y = max(sign * v, FLOOR)
                if c[ci] is None:
                    ax.plot([c[key]], [y], "o", color="C0", mfc="none")
                    continue
                lo = max(sign * v - c[ci], FLOOR)  # an interval that holds zero: to the floor
                ax.errorbar([c[key]], [y], yerr=[[y - lo], [sign * v + c[ci] - y]], fmt="o",
                            color="C0", capsize=3)
            ax.plot([], [], "o", color="C0", label="SPH (16k, 95 % interval)")
            ax.set_yscale("log")
            ax.set_ylim(bottom=FLOOR)
            if col == 0:
                ax.set_xscale("symlog", linthresh=1.0)
                ax.set_xlim(-0.1, 50.0)
                ax.set_ylabel(name)
            ax.set_xlabel(label)
            ax.legend(fontsize=7)
    fig.suptitle("Structural lubricity: k_x = 200 K, V = 1 m/s, γ = 1e6/s, periodic track")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
