#!/usr/bin/python3
"""Contact and load: figures/contact_area.png from the contact sweep.

Usage: /usr/bin/python3 scripts/plot_contact.py SWEEP_DIR [--out PNG]
       (SWEEP_DIR: `tribosph sweep configs/paper/sweeps/contact.toml --out SWEEP_DIR`)

Three panels against the load L (load.normal_load_uN), log-log, one series per slider face
(slider.shape, with the Hurst exponent of a self-affine one):
- the real contact area A_r (summary.json's mean_contact_area_m2, the window mean of the slider's
  surface particles with an interface spring times a_CG^2) with its 95 % interval;
- the friction force of the drive's work, drive CoF x <F_nor> (the losses per a_CG of sliding over
  a_CG: what the drive pays per distance), with its 95 % interval (drive_cof_ci95 x <F_nor>),
  on a symmetric log scale (a window that gives energy back is negative);
- the drive CoF itself, alike;
with the lines L^1 and L^(2/3) (Hertz's single asperity) through each series' lowest load.
Prints the table it draws (with the friction per contact particle, F / N_contact, and the
interface's and the damping's losses per a_CG of the energy ledger). Exit status 2 on a missing
input.
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from sweep_figure import completed_runs, save, text  # noqa: E402


def face(slider):
    """The slider face's label: its shape and the parameters that tell its cases apart."""
    shape = slider.get("shape", "flat")
    if shape == "sphere":
        return f"sphere R = {slider.get('shape_radius_um', 20.0):g} um"
    if shape == "self_affine":
        return (f"self-affine H = {slider.get('shape_hurst', 0.8):g}, "
                f"rms {slider.get('shape_rms_um', 0.3):g} um")
    return shape


def cases(runs):
    rows = []
    for run in runs:
        s, cfg = run.summary, run.config
        load = cfg["load"]["normal_load_uN"] * 1e-6
        f_nor, drive, drive_ci = s.get("mean_F_nor_N"), s.get("drive_cof"), s.get("drive_cof_ci95")
        area, a_cg = s.get("mean_contact_area_m2"), s["a_cg_m"]
        force = drive * f_nor if drive is not None and f_nor is not None else None
        rows.append({"face": face(cfg.get("slider", {})), "load": load, "F_nor": f_nor,
                     "area": area, "area_ci": s.get("mean_contact_area_ci95_m2"),
                     "contacts": area / a_cg**2 if area is not None else None,
                     "drive": drive, "drive_ci": drive_ci, "force": force,
                     "force_ci": drive_ci * f_nor if drive_ci is not None and f_nor else None,
                     "ratio": s.get("ratio_of_means_cof"),
                     "ratio_ci": s.get("ratio_of_means_cof_ci95"), "blocks": s.get("blocks"),
                     "stick": s.get("stick_fraction"), "error": s.get("energy_balance_error"),
                     "interface": s.get("interface_loss_per_a_cg_J"),
                     "damping": s.get("damping_loss_per_a_cg_J"),
                     "sliding": cfg["run"]["sliding_um"],
                     "particles": s.get("n_particles")})
    return sorted(rows, key=lambda r: (r["face"], r["load"]))


def print_table(rows):
    print("| slider face | L (uN) | <F_nor> (uN) | A_r (um^2) | 95 % | contact particles | "
          "drive CoF | 95 % | friction force (nN) | per contact (nN) | ratio of means | 95 % | "
          "blocks | stick fraction | interface loss (J/a_CG) | damping loss (J/a_CG) | "
          "sliding (um) | energy error |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        per_contact = r["force"] / r["contacts"] if r["force"] is not None and r["contacts"] \
            else None
        print(f"| {r['face']} | {r['load'] * 1e6:.4g} | {text(r['F_nor'] and r['F_nor'] * 1e6, '.4g')} | "
              f"{text(r['area'] and r['area'] * 1e12, '.4g')} | "
              f"{text(r['area_ci'] and r['area_ci'] * 1e12, '.2g')} | "
              f"{text(r['contacts'], '.4g')} | {text(r['drive'], '.3g')} | "
              f"{text(r['drive_ci'], '.2g')} | {text(r['force'] and r['force'] * 1e9, '.3g')} | "
              f"{text(per_contact and per_contact * 1e9, '.3g')} | {text(r['ratio'], '.3g')} | "
              f"{text(r['ratio_ci'], '.2g')} | {r['blocks']} | {text(r['stick'], '.3f')} | "
              f"{text(r['interface'], '.2e')} | {text(r['damping'], '.2e')} | {r['sliding']:g} | "
              f"{text(r['error'], '.1e')} |")


def main():
    args, runs = completed_runs("plot_contact.py", __doc__.splitlines()[0], "contact_area.png")
    rows = cases(runs)
    print_table(rows)
    faces = sorted({r["face"] for r in rows})
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6))
    # (key, its interval, scale, label, the symlog scale's linear range; None: log)
    panels = [("area", "area_ci", 1e12, "real contact area A_r (um^2)", None),
              ("force", "force_ci", 1e9, "friction force, drive CoF x <F_nor> (nN)", 1.0),
              ("drive", "drive_ci", 1.0, "drive CoF", 1e-2)]
    for ax, (key, ci, scale, label, linear) in zip(axes, panels):
        for n, f in enumerate(faces):
            group = [r for r in rows if r["face"] == f and r[key] is not None
                     and (linear is not None or r[key] > 0)]
            if not group:
                continue
            colour = f"C{n}"
            loads = [r["load"] * 1e6 for r in group]
            values = [r[key] * scale for r in group]
            upper = [(r[ci] or 0.0) * scale for r in group]
            lower = upper if linear is not None else \
                [min(v * (1 - 1e-9), u) for v, u in zip(values, upper)]  # log: above zero
            ax.errorbar(loads, values, yerr=[lower, upper], fmt="o-", color=colour, capsize=3,
                        label=f)
            if key != "drive" and values[0] > 0:  # the laws through the lowest load
                l0, v0 = loads[0], values[0]
                span = [l0, loads[-1]]
                ax.plot(span, [v0 * (x / l0) for x in span], ":", color=colour, lw=1)
                ax.plot(span, [v0 * (x / l0) ** (2 / 3) for x in span], "--", color=colour,
                        lw=1)
        ax.plot([], [], "k:", lw=1, label="L^1")
        ax.plot([], [], "k--", lw=1, label="L^(2/3)")
        ax.set_xscale("log")
        if linear is None:
            ax.set_yscale("log")
        else:
            ax.set_yscale("symlog", linthresh=linear)
            ax.axhline(0.0, color="grey", lw=0.5)
        ax.set_xlabel("load L (uN)")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    fig.suptitle("Contact and load: 16k, k_x = 200 K, V = 1 m/s, γ = 1e6/s, drive.spring_axes = x")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
