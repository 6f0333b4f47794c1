#!/usr/bin/python3
"""Prints the numbers quoted in REPRODUCTION.md, as Markdown tables, from the sweeps of
`make reproduce`: one table per sweep, then the 432 000-particle cases of fig4 and fig5 against
the 16 000-particle ones, then the stick-slip map (its estimates, the stick fraction and mean CoF
per velocity and stiffness, where the drive's work goes).

Usage: /usr/bin/python3 scripts/summarize_reproduction.py [RESULTS_DIR]   (default results/reproduce)
       /usr/bin/python3 scripts/summarize_reproduction.py --terms CASE_DIR
         the two terms of F_fri (13) and F_nor (14), the contacts and the energy budget of one run,
         over its steady window (from one a_CG of sliding on)
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import stick_slip_estimates  # noqa: E402
import tribosph  # noqa: E402

COLUMNS = [
    ("state", "state", None),
    ("steps", "steps", None),
    ("courant", "C", "{:.3g}"),
    ("mean_cof", "mean CoF", "{:.2e}"),
    ("ratio_of_means_cof", "<F_fri>/<F_nor>", "{:.2e}"),
    ("mean_abs_cof", "mean abs CoF", "{:.3f}"),
    ("cof_amplitude", "CoF ampl.", "{:.3f}"),
    ("mean_F_fri_N", "<F_fri> (N)", "{:.2e}"),
    ("mean_F_nor_N", "<F_nor> (N)", "{:.3e}"),
    ("F_fri_amplitude_N", "F_fri ampl. (N)", "{:.3e}"),
    ("period_over_a_cg", "period/a_CG", "{:.5f}"),
    ("stick_slip_period_spread_m", "spread (m)", "{:.1e}"),
    ("bottom_vx_min_m_s", "vx min", "{:.5f}"),
    ("bottom_vx_max_m_s", "vx max", "{:.5f}"),
    ("energy_balance_error", "energy err", "{:.1e}"),
    ("wall_s", "wall (s)", "{:.0f}"),
]


def cell(row, key, fmt):
    v = row.get(key, "")
    if v == "" or fmt is None:
        return v or "–"
    try:
        return fmt.format(float(v))
    except ValueError:
        return v


def force_terms(case_dir):
    run = tribosph.load_run(case_dir)
    data, summary = run.timeseries, run.summary
    window = data["sliding_m"] >= summary["a_cg_m"]
    print(f"\n### force terms of `{case_dir}` (sliding >= a_CG)\n")
    print("| column | mean | min | max |\n|---|---|---|---|")
    for key in ["F_fri_spring_N", "F_fri_interface_N", "F_nor_spring_N", "F_nor_interface_N",
                "contacts", "bottom_vx_m_s"]:
        v = data[key][window]
        print(f"| {key} | {v.mean():.7g} | {v.min():.7g} | {v.max():.7g} |")
    print("\n| energy term (whole run) | J |\n|---|---|")
    for key in ["delta_kinetic_J", "delta_internal_J", "delta_spring_J", "work_drive_J",
                "work_dissipation_J", "work_load_J", "work_interface_J", "heat_viscosity_J",
                "energy_balance_error"]:
        print(f"| {key} | {summary[key]:.4g} |")
    return 0


def read_sweep(path):
    """The rows of the sweep whose sweep.csv is `path`, and its swept (dotted) keys."""
    sweep = tribosph.load_sweep(os.path.dirname(path))
    return sweep.rows, [f for f in sweep.names[2:] if "." in f]


def compare_systems(results, name):
    """The 432 000-particle cases of sweep NAME-432k against the same cases of NAME-16k; for a
    load sweep, also what the load changes from its smallest to its largest value."""
    small_path = os.path.join(results, name + "-16k", "sweep.csv")
    large_path = os.path.join(results, name + "-432k", "sweep.csv")
    if not (os.path.isfile(small_path) and os.path.isfile(large_path)):
        return
    small, swept = read_sweep(small_path)
    large, _ = read_sweep(large_path)
    done = lambda r: r.get("state") == "completed"
    by_key = {tuple(r[k] for k in swept): r for r in small if done(r)}
    pairs = [(by_key[tuple(r[k] for k in swept)], r) for r in large
             if done(r) and tuple(r[k] for k in swept) in by_key]
    if not pairs:
        return
    f = lambda r, k: float(r[k])
    print(f"\n### {name}: 432k against 16k ({len(pairs)} cases completed in both)\n")
    head = [k.split(".")[-1] for k in swept]
    print("| " + " | ".join(head + ["mean abs CoF 16k", "mean abs CoF 432k", "432k/16k - 1",
                                    "<F_nor> 432k/16k"]) + " |")
    print("|" + "---|" * (len(head) + 4))
    for s, l in pairs:
        print("| " + " | ".join([l[k] for k in swept] + [
            f"{f(s, 'mean_abs_cof'):.5f}", f"{f(l, 'mean_abs_cof'):.5f}",
            f"{f(l, 'mean_abs_cof') / f(s, 'mean_abs_cof') - 1:+.3%}",
            f"{f(l, 'mean_F_nor_N') / f(s, 'mean_F_nor_N'):.4f}"]) + " |")
    load = "load.normal_load_uN"
    if load not in swept:
        return
    others = [k for k in swept if k != load]
    groups = {}
    for s, l in pairs:
        groups.setdefault(tuple(l[k] for k in others), []).append((f(l, load), s, l))
    print("\nFrom the smallest to the largest load of each group:\n")
    print("| " + " | ".join([k.split(".")[-1] for k in others] + [
        "loads (uN)", "d<F_nor> 16k (N)", "d<F_nor> 432k (N)", "432k/16k shift",
        "d<F_nor>/<F_nor> 16k", "d<F_nor>/<F_nor> 432k", "d mean abs CoF 16k",
        "d mean abs CoF 432k"]) + " |")
    print("|" + "---|" * (len(others) + 8))
    for key, cases in groups.items():
        cases.sort(key=lambda c: c[0])
        (lo, s0, l0), (hi, s1, l1) = cases[0], cases[-1]
        ds = f(s1, "mean_F_nor_N") - f(s0, "mean_F_nor_N")
        dl = f(l1, "mean_F_nor_N") - f(l0, "mean_F_nor_N")
        print("| " + " | ".join(list(key) + [
            f"{lo:g} -> {hi:g}", f"{ds:.3e}", f"{dl:.3e}", f"{dl / ds:.3f}",
            f"{ds / f(s0, 'mean_F_nor_N'):+.3%}", f"{dl / f(l0, 'mean_F_nor_N'):+.3%}",
            f"{f(s1, 'mean_abs_cof') / f(s0, 'mean_abs_cof') - 1:+.3%}",
            f"{f(l1, 'mean_abs_cof') / f(l0, 'mean_abs_cof') - 1:+.3%}"]) + " |")


MAP_COLUMNS = [
    ("state", "state", None),
    ("steps", "steps", None),
    ("stick_fraction", "stick fraction", "{:.3f}"),
    ("mean_cof", "mean CoF", "{:.3g}"),
    ("mean_cof_ci95", "95 %", "{:.2g}"),
    ("blocks", "blocks", None),
    ("steady_energy", "steady", None),
    ("mean_abs_cof", "mean abs CoF", "{:.3g}"),
    ("bottom_vx_min_m_s", "vx min", "{:.3g}"),
    ("bottom_vx_max_m_s", "vx max", "{:.3g}"),
    ("drive_work_per_a_cg_J", "drive W/a_CG (J)", "{:.3e}"),
    ("interface_loss_per_a_cg_J", "interface", "{:.3e}"),
    ("damping_loss_per_a_cg_J", "damping", "{:.3e}"),
    ("viscous_heat_per_a_cg_J", "viscous", "{:.3e}"),
    ("stored_per_a_cg_J", "stored", "{:.3e}"),
    ("energy_balance_error", "energy err", "{:.1e}"),
    ("wall_s", "wall (s)", "{:.0f}"),
]
START_KEY, V_KEY, K_KEY = "drive.slider_initial_velocity", "drive.velocity_m_s", "interface.kx_over_K"


def value(row, key):
    try:
        return float(row.get(key, "") or "nan")
    except ValueError:
        return math.nan


def g(x, fmt):
    """x formatted, or a dash when it is not a number."""
    return "–" if math.isnan(x) else fmt.format(x)


def interval(row):
    """'± the 95 % interval' of the mean CoF, or '(n blocks)' where the window has fewer than 10
    (summary.json's mean_cof_ci95 is null there: no interval from a handful of block means)."""
    ci = value(row, "mean_cof_ci95")
    if not math.isnan(ci):
        return f"± {ci:.2g}"
    n = row.get("blocks", "–")
    return f"({n} block{'' if n == '1' else 's'})"


def stick_slip_map(results):
    """The stick-slip map: the estimates for its configuration, per start a velocity x stiffness
    table of stick fraction and mean CoF (+- its 95 % interval from batch means, or the block
    count where the window holds fewer than 10 blocks), every case's energy per a_CG,
    and the summary numbers (where it sticks, the mean friction there, the paper's point)."""
    path = os.path.join(results, "stick-slip-map", "sweep.csv")
    if not os.path.isfile(path):
        return
    rows, _ = read_sweep(path)
    done = [r for r in rows if r.get("state") == "completed"]
    print(f"\n### stick-slip map: {len(done)} of {len(rows)} cases completed\n")
    if not rows:
        return
    case_dir = os.path.join(results, "stick-slip-map", rows[0]["dir"])
    config = os.path.join(case_dir, "config.toml")
    ks = sorted({value(r, K_KEY) for r in rows})
    vs = sorted({value(r, V_KEY) for r in rows}, reverse=True)
    if os.path.isfile(config):
        print("Estimates (`scripts/stick_slip_estimates.py` on the cases' configuration):\n")
        stick_slip_estimates.print_table(stick_slip_estimates.load(config).summary(ks))
    for start in sorted({r.get(START_KEY, "") for r in rows}):
        print(f"\nstart = {start}: stick fraction / mean CoF ± 95 % (or: n blocks, fewer than 10) "
              "(rows V in m/s, columns k_x/K)\n")
        print("| V \\ k_x/K | " + " | ".join(f"{k:g}" for k in ks) + " |")
        print("|---|" + "---|" * len(ks))
        for v in vs:
            cells = []
            for k in ks:
                match = [r for r in rows if r.get(START_KEY) == start and value(r, V_KEY) == v
                         and value(r, K_KEY) == k]
                if not match or match[0].get("state") != "completed":
                    cells.append(match[0].get("state") or "–" if match else "–")
                    continue
                r = match[0]
                cells.append(f"{g(value(r, 'stick_fraction'), '{:.2f}')} / "
                             f"{g(value(r, 'mean_cof'), '{:.3g}')} {interval(r)}")
            print(f"| {v:g} | " + " | ".join(cells) + " |")
    print("\nEvery case (energies per a_CG of sliding over the window; drive W = interface + "
          "damping + viscous + stored):\n")
    head = ["V (m/s)", "k_x/K", "start"] + [c[1] for c in MAP_COLUMNS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print("| " + " | ".join([r.get(V_KEY, ""), r.get(K_KEY, ""), r.get(START_KEY, "")] +
                                [cell(r, k, f) for k, _, f in MAP_COLUMNS]) + " |")
    if not done:
        return
    sticking = [r for r in done if value(r, "stick_fraction") >= 0.5]
    print(f"\nCases with stick fraction >= 0.5: {len(sticking)} of {len(done)}")
    for r in sticking:
        print(f"  {r[START_KEY]}, V = {r[V_KEY]} m/s, k_x = {r[K_KEY]} K: stick fraction "
              f"{value(r, 'stick_fraction'):.2f}, mean CoF {value(r, 'mean_cof'):.3g} "
              f"{interval(r)}, mean |CoF| "
              f"{value(r, 'mean_abs_cof'):.3g}")
    errors = [value(r, "energy_balance_error") for r in done]
    errors = [e for e in errors if not math.isnan(e)]
    if errors:
        print(f"Energy balance error over the completed cases: {min(errors):.1e} … {max(errors):.1e}")
    for r in done:
        if value(r, V_KEY) == 100.0 and value(r, K_KEY) == 0.2:
            print(f"The paper's point (V = 100 m/s, k_x = 0.2 K), {r[START_KEY]}: stick fraction "
                  f"{value(r, 'stick_fraction'):.3f}, mean CoF {value(r, 'mean_cof'):.3g} "
                  f"{interval(r)}, bottom layer {value(r, 'bottom_vx_min_m_s'):.4g}"
                  f" … {value(r, 'bottom_vx_max_m_s'):.4g} m/s")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--terms":
        return force_terms(sys.argv[2])
    results = sys.argv[1] if len(sys.argv) > 1 else "results/reproduce"
    if not os.path.isdir(results):
        print(f"summarize_reproduction: {results}: not a directory", file=sys.stderr)
        return 2
    for name in sorted(os.listdir(results)):
        path = os.path.join(results, name, "sweep.csv")
        if not os.path.isfile(path):
            continue
        rows, swept = read_sweep(path)
        print(f"\n### {name}  (`{path}`)\n")
        head = [k.split(".")[-1] for k in swept] + [c[1] for c in COLUMNS]
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join([r.get(k, "") for k in swept] +
                                    [cell(r, k, f) for k, _, f in COLUMNS]) + " |")
    for name in ("fig4", "fig5"):
        compare_systems(results, name)
    stick_slip_map(results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
