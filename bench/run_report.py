#!/usr/bin/python3
"""Prints the Markdown report of bench/run.sh.

Usage: /usr/bin/python3 bench/run_report.py CASES_TSV PEAK_TXT

CASES_TSV: one run per line, tab-separated: label, threads, summary.json of the run, the
`tribosph model --json` output of its configuration, peak RSS in KiB (/usr/bin/time -v).
PEAK_TXT: the output of tribosph_peak, printed as it is; its line
`peak_fma_gflops_all=... t_exp_ns_all=...` gives the peaks (FP64, and FP32 for the floor of
run.precision = "mixed").

The pair counts are nominal: n̄ = neighbours_in_cutoff, the lattice neighbours of an interior
particle within κ h0; a full-list pass visits N n̄ entries (each pair once per
direction), N n̄ / 2 distinct pairs.
"""

import json
import sys

FLOPS_PER_PAIR = 150  # the estimate of the flops of one distinct pair
FLOOR_CASE = "432k"
FLOOR_THREADS = 2
TARGET_RATIO = 3.0


def read_cases(path):
    cases = []
    with open(path) as f:
        for line in f:
            label, threads, summary, model, rss_kib = line.rstrip("\n").split("\t")
            with open(summary) as s, open(model) as m:
                cases.append({"label": label, "threads": int(threads), "summary": json.load(s),
                              "model": json.load(m), "rss_bytes": int(rss_kib) * 1024})
    return cases


def read_peak(path):
    """The text of tribosph_peak and its machine-readable values."""
    with open(path) as f:
        text = f.read()
    for line in text.splitlines():
        if line.startswith("peak_fma_gflops_all="):
            return text, {k: float(v) for k, v in (kv.split("=") for kv in line.split())}
    sys.exit("run_report.py: no peak_fma_gflops_all= line in " + path)


def step_time(case):
    """The step loop's wall time per step (summary.json's loop_wall_s; wall_s, which adds the
    first row and the last checkpoint, in a summary from before loop_wall_s)."""
    s = case["summary"]
    return s.get("loop_wall_s", s["wall_s"]) / s["steps"]


def precision(case):
    return case["summary"].get("precision", "double")


def print_cases(cases):
    print("| case | precision | N | threads | steps | wall per step [ms] | run's wall_s per step [ms] "
          "| particle-steps/s "
          "| pair visits/s (N·n̄ per step, each pair both ways) | distinct pairs/s (N·n̄/2 per step) "
          "| n̄ | list rebuilds | peak RSS [MiB] | bytes per particle |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for c in cases:
        s, n_bar = c["summary"], c["model"]["neighbours_in_cutoff"]
        n, t = s["n_particles"], step_time(c)
        print(f"| {c['label']} | {precision(c)} | {n} | {c['threads']} | {s['steps']} | {t * 1e3:.2f} "
              f"| {s['wall_s'] / s['steps'] * 1e3:.2f} | {s['particle_steps_per_s']:.3g} "
              f"| {n * n_bar / t:.3g} | {n * n_bar / 2 / t:.3g} "
              f"| {n_bar} | {s['neighbour_rebuilds']} | {c['rss_bytes'] / 2**20:.0f} "
              f"| {c['rss_bytes'] / n:.0f} |")


def print_floor(cases, peak):
    """T_floor of the FLOOR_CASE step at FLOOR_THREADS, per precision: the FP64 peaks for
    double, the FP32 ones for mixed."""
    peaks = {"double": ("peak_fma_gflops_all", "t_exp_ns_all"),
             "mixed": ("peak_fma32_gflops_all", "t_exp32_ns_all")}
    threads = int(peak["threads"])
    print(f"\nT_floor = P × ({FLOPS_PER_PAIR} / F_peak + t_exp), "
          f"P = N·n̄/2 distinct pairs, F_peak and t_exp with all {threads} threads "
          "(t_exp as throughput: wall time / exps of all threads); for mixed precision the FP32 "
          "peak and the single-precision exp.\n")
    if threads != FLOOR_THREADS:
        print(f"Note: the peaks are for {threads} threads, the step time for {FLOOR_THREADS}.\n")
    print("| precision | P | F_peak [GFLOP/s] | t_exp [ns] | T_floor [ms] "
          f"| wall per step, {FLOOR_THREADS} threads [ms] | ratio (target ≤ {TARGET_RATIO:g}) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, (fma_key, exp_key) in peaks.items():
        case = next((c for c in cases if c["label"] == FLOOR_CASE and precision(c) == name
                     and c["threads"] == FLOOR_THREADS), None)
        if case is None or fma_key not in peak:
            continue
        n = case["summary"]["n_particles"]
        pairs = n * case["model"]["neighbours_in_cutoff"] / 2
        f_peak, t_exp = peak[fma_key], peak[exp_key]
        floor = pairs * (FLOPS_PER_PAIR / (f_peak * 1e9) + t_exp * 1e-9)
        print(f"| {name} | {pairs:.4g} | {f_peak:.1f} | {t_exp:.3f} | {floor * 1e3:.1f} "
              f"| {step_time(case) * 1e3:.1f} | {step_time(case) / floor:.2f} |")


def print_speedups(cases):
    """The mixed step against the double one of the same case and threads (same run)."""
    rows = []
    for c in cases:
        if precision(c) != "mixed":
            continue
        d = next((x for x in cases if x["label"] == c["label"] and x["threads"] == c["threads"]
                  and precision(x) == "double"), None)
        if d is not None:
            rows.append(f"| {c['label']} | {c['threads']} | {step_time(d) * 1e3:.2f} "
                        f"| {step_time(c) * 1e3:.2f} | {step_time(d) / step_time(c):.2f} |")
    if rows:
        print("\n### Mixed against double precision\n")
        print("| case | threads | double [ms per step] | mixed [ms per step] | speed-up |")
        print("|---|---:|---:|---:|---:|")
        print("\n".join(rows))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    cases = read_cases(sys.argv[1])
    peak_text, peak = read_peak(sys.argv[2])
    print("### Whole runs (wall time of the step loop, summary.json's loop_wall_s; the run's "
          "wall_s adds its first row and last checkpoint; peak RSS of the whole process)\n")
    print_cases(cases)
    print("\n### This machine (tribosph_peak)\n")
    print(peak_text.rstrip())
    print(f"\n### Floor of the {FLOOR_CASE} step")
    print_floor(cases, peak)
    print_speedups(cases)


if __name__ == "__main__":
    main()
