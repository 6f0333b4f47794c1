#!/usr/bin/env bash
# Time to solution: wall time per simulated nanosecond of whole runs, this build against an
# earlier binary (issue 13). Each case runs to its end (no run.steps), so the cost of a step and
# the number of steps both count; the runs alternate between the binaries, REPEATS times, and the
# report gives medians and the ratio of the medians of one run of this script.
#
# Usage: bench/time_to_solution.sh [OLD_BINARY]
#   OLD_BINARY: a tribosph binary of an earlier commit (e.g. built from bb88a71, the last commit
#   before the staggered scheme); without it only this build is timed.
# Environment: BUILD_DIR (build), REPEATS (3), THREADS (2), SLIDING_432K_UM (0.855, one a_CG),
#   EXTRA_NEW: more runs of this build, "case|label|--set k=v --set k=v;case|label|..." with
#   case 16k or 432k (default: the 16k case at the paper's dt of 285 ps).
set -euo pipefail

cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
REPEATS=${REPEATS:-3}
THREADS=${THREADS:-2}
SLIDING_432K_UM=${SLIDING_432K_UM:-0.855}
EXTRA_NEW=${EXTRA_NEW:-"16k|paper dt 285 ps|--set run.dt_ps=285.0"}
OLD=${1:-}
PYTHON=/usr/bin/python3

fail() { echo "bench/time_to_solution.sh: $*" >&2; exit 1; }
[[ -x $PYTHON ]] || fail "$PYTHON is missing"
[[ -f $BUILD_DIR/CMakeCache.txt ]] || fail "no build in $BUILD_DIR: run 'make build' first"
[[ -z $OLD || -x $OLD ]] || fail "$OLD is not an executable"
cmake --build "$BUILD_DIR" -j "$(nproc)" --target tribosph >&2
NEW=$BUILD_DIR/tribosph

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
table=$work/runs.tsv

# timed_run LABEL BINARY CASE CONFIG [--set k=v]...: one whole run, one line in $table.
timed_run() {
    local label=$1 binary=$2 case_name=$3 config=$4
    shift 4
    local out=$work/run
    rm -rf "$out"
    echo "running $label, $case_name" >&2
    local start end
    start=$(date +%s%N)
    "$binary" run "$config" --out "$out" --quiet --force --set "run.threads=$THREADS" "$@"
    end=$(date +%s%N)
    printf '%s\t%s\t%s\t%s\n' "$label" "$case_name" "$(tr -d '\n' <"$out/summary.json")" \
        "$(((end - start) / 1000000))" >>"$table"
}

cases=("16k|configs/paper/reference-16k.toml|"
       "432k|configs/paper/reference-432k.toml|--set run.sliding_um=$SLIDING_432K_UM")
for ((r = 0; r < REPEATS; ++r)); do
    for entry in "${cases[@]}"; do
        IFS='|' read -r case_name config sets <<<"$entry"
        # shellcheck disable=SC2086 # the sets are words
        [[ -n $OLD ]] && timed_run "previous" "$OLD" "$case_name" "$config" $sets
        # shellcheck disable=SC2086
        timed_run "this build" "$NEW" "$case_name" "$config" $sets
        IFS=';' read -r -a extras <<<"$EXTRA_NEW"
        for extra in "${extras[@]}"; do
            [[ -z $extra ]] && continue
            IFS='|' read -r extra_case extra_label extra_sets <<<"$extra"
            [[ $extra_case == "$case_name" ]] || continue
            # shellcheck disable=SC2086
            timed_run "this build, $extra_label" "$NEW" "$case_name" "$config" $sets $extra_sets
        done
    done
done

"$PYTHON" - "$table" "$THREADS" "$REPEATS" <<'EOF'
import json, statistics, sys
from collections import OrderedDict

path, threads, repeats = sys.argv[1], sys.argv[2], sys.argv[3]
runs = OrderedDict()
for line in open(path):
    label, case, summary, total = line.rstrip("\n").split("\t")
    runs.setdefault((case, label), []).append((json.loads(summary), 1e-3 * float(total)))

print(f"threads {threads}, medians of {repeats} alternating runs\n")
print("| case | binary | scheme | C | limited by | dt [ps] | steps | ms per step | step loop [s] "
      "| whole process [s] | loop s per simulated ns | whole s per simulated ns | speed-up (loop) "
      "| speed-up (whole) | energy balance error | mean abs CoF |")
print("|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
base = {}
for (case, label), rs in runs.items():
    s = rs[0][0]
    loop = statistics.median(r[0]["wall_s"] for r in rs)
    whole = statistics.median(r[1] for r in rs)
    simulated_ns = s["steps"] * s["dt_s"] * 1e9
    per_ns, whole_per_ns = loop / simulated_ns, whole / simulated_ns
    if case not in base:
        base[case] = (per_ns, whole_per_ns)
    cof = s.get("mean_abs_cof")
    print(f"| {case} | {label} | {s.get('integrator', 'kdk')} | {s['courant']:.4g} "
          f"| {s.get('dt_limited_by', 'shear wave')} | {s['dt_s'] * 1e12:.1f} | {s['steps']} "
          f"| {1e3 * loop / s['steps']:.2f} | {loop:.2f} | {whole:.2f} | {per_ns:.4f} "
          f"| {whole_per_ns:.4f} | {base[case][0] / per_ns:.2f} | {base[case][1] / whole_per_ns:.2f} "
          f"| {s['energy_balance_error']:.2e} | {'' if cof is None else f'{cof:.5f}'} |")
EOF
