#!/usr/bin/env bash
# Whole-run benchmark of the paper's reference cases (issue "Performance: benchmarks").
# Runs build/tribosph on the 16 000- and 432 000-particle cases at 1 and 2 threads under
# /usr/bin/time -v, then build/bench/tribosph_peak, and prints Markdown tables: time per step,
# particle-steps/s, pair interactions/s, neighbour-list rebuilds, peak memory, and the 432k
# step time against the floor P (150 / F_peak + t_exp). See bench/README.md.
#
# Environment: BUILD_DIR (build), STEPS_16K (200), STEPS_432K (10), THREADS ("1 2"),
# PRECISIONS ("double mixed": run.precision of each case, each case run in each),
# RUN_500=1 adds N_l = 500 (3 456 000 particles) with STEPS_500 (200) steps at THREADS_500 (2).
set -euo pipefail

cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
STEPS_16K=${STEPS_16K:-200}
STEPS_432K=${STEPS_432K:-10}
THREADS=${THREADS:-"1 2"}
PRECISIONS=${PRECISIONS:-"double mixed"}
RUN_500=${RUN_500:-0}
STEPS_500=${STEPS_500:-200}
THREADS_500=${THREADS_500:-2}
PYTHON=/usr/bin/python3
TIME=/usr/bin/time

fail() { echo "bench/run.sh: $*" >&2; exit 1; }
[[ -x $TIME ]] || fail "$TIME is missing (Debian package 'time')"
[[ -x $PYTHON ]] || fail "$PYTHON is missing"
[[ -f $BUILD_DIR/CMakeCache.txt ]] || fail "no build in $BUILD_DIR: run 'make build' first"
# A build directory configured before bench/ existed has no bench targets yet.
[[ -d $BUILD_DIR/bench ]] || cmake -S . -B "$BUILD_DIR" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)" --target tribosph tribosph_peak >&2

tribosph=$BUILD_DIR/tribosph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=$work/cases.tsv

# run_case LABEL CONFIG STEPS THREADS [--set k=v]...: one timed run, one line in $cases.
run_case() {
    local label=$1 config=$2 steps=$3 threads=$4
    shift 4
    local out=$work/$label-t$threads-$(echo "$*" | md5sum | cut -c1-8)
    echo "running $label, $threads thread(s), $steps steps" >&2
    "$tribosph" model "$config" "$@" --json >"$out.model.json"
    "$TIME" -v -o "$out.time" "$tribosph" run "$config" --out "$out" --quiet --force \
        --set "run.steps=$steps" --set "run.threads=$threads" "$@"
    local rss_kib
    rss_kib=$(awk -F': *' '/Maximum resident set size/ {print $2}' "$out.time")
    printf '%s\t%s\t%s\t%s\t%s\n' "$label" "$threads" "$out/summary.json" "$out.model.json" \
        "$rss_kib" >>"$cases"
}

for precision in $PRECISIONS; do
    for threads in $THREADS; do
        run_case 16k configs/paper/reference-16k.toml "$STEPS_16K" "$threads" \
            --set "run.precision=\"$precision\""
    done
done
for precision in $PRECISIONS; do
    for threads in $THREADS; do
        run_case 432k configs/paper/reference-432k.toml "$STEPS_432K" "$threads" \
            --set "run.precision=\"$precision\""
    done
done
if [[ $RUN_500 == 1 ]]; then
    for precision in $PRECISIONS; do
        run_case 3456k configs/paper/reference-432k.toml "$STEPS_500" "$THREADS_500" \
            --set model.n_l=500 --set "run.precision=\"$precision\""
    done
fi

echo "running tribosph_peak" >&2
"$BUILD_DIR/bench/tribosph_peak" >"$work/peak.txt"
"$PYTHON" bench/run_report.py "$cases" "$work/peak.txt"
