#!/usr/bin/python3
"""Prints the numbers quoted in REPRODUCTION.md, as Markdown tables, from the sweeps of
`make reproduce`.

Usage: /usr/bin/python3 scripts/summarize_reproduction.py [RESULTS_DIR]   (default results/reproduce)
       /usr/bin/python3 scripts/summarize_reproduction.py --terms CASE_DIR
         the two terms of F_fri (13) and F_nor (14), the contacts and the energy budget of one run,
         over its steady window (from one a_CG of sliding on)
"""
import csv
import os
import sys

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
    import json

    import numpy as np

    data = np.genfromtxt(os.path.join(case_dir, "timeseries.csv"), delimiter=",", names=True)
    with open(os.path.join(case_dir, "summary.json")) as f:
        summary = json.load(f)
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
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            fields = reader.fieldnames or []
        swept = [f for f in fields[2:] if "." in f]  # configuration keys are dotted
        print(f"\n### {name}  (`{path}`)\n")
        head = [k.split(".")[-1] for k in swept] + [c[1] for c in COLUMNS]
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join([r.get(k, "") for k in swept] +
                                    [cell(r, k, f) for k, _, f in COLUMNS]) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
