#!/usr/bin/env bash
# Strong and weak scaling of `tribosph run` over MPI ranks x OpenMP threads (docs/mpi.md;
# BENCHMARKS.md: Scaling over ranks). Prints a Markdown table: layout, particles, ghost copies, time
# per step (median of REPEAT runs), particle-steps/s, and the efficiency against the 1 x 1 run
# of the same problem (strong: T1 / (P T_P); weak: T1 / T_P with P times the particles).
#
#   bench/mpi_scaling.sh                 # 432k strong (1x1, 1x2, 2x1), 16k -> 32k weak (1x1, 2x1)
#   STEPS=20 REPEAT=3 LAYOUTS="1x1 1x2 2x1" bench/mpi_scaling.sh
#
# Layout RxT = R ranks x T threads. On a machine with C cores keep R*T <= C.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
STEPS=${STEPS:-20}
STEPS_WEAK=${STEPS_WEAK:-200}
REPEAT=${REPEAT:-3}
LAYOUTS=${LAYOUTS:-"1x1 1x2 2x1"}
MPIEXEC=${MPIEXEC:-mpirun}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake --build "$BUILD_DIR" -j "$(nproc)" --target tribosph >&2
tribosph=$BUILD_DIR/tribosph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# one LABEL LAYOUT STEPS CONFIG [--set k=v]...: prints "seconds-per-step ghosts particles"
one() {
    local label=$1 layout=$2 steps=$3 config=$4
    shift 4
    local ranks=${layout%x*} threads=${layout#*x} out=$work/$label-$layout
    local launch=()
    [[ $ranks -gt 1 ]] && launch=("$MPIEXEC" --oversubscribe -np "$ranks")
    local times=()
    for ((k = 0; k < REPEAT; ++k)); do
        rm -rf "$out"
        "${launch[@]}" "$tribosph" run "$config" --out "$out" --quiet \
            --set "run.steps=$steps" --set "run.threads=$threads" "$@"
        times+=("$(/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); \
print(s['wall_s']/s['steps'])" "$out/summary.json")")
    done
    local median
    median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); \
print(sys.argv[2], s['ghost_particles'], s['n_particles'])" "$out/summary.json" "$median"
}

echo "| problem | layout (ranks x threads) | particles | ghost copies | s/step (median of $REPEAT) | particle-steps/s | efficiency |"
echo "|---|---|---:|---:|---:|---:|---:|"
base=""
for layout in $LAYOUTS; do
    read -r t ghosts n < <(one strong "$layout" "$STEPS" configs/paper/reference-432k.toml)
    [[ -z $base ]] && base=$t
    p=$(( ${layout%x*} * ${layout#*x} ))
    awk -v l="$layout" -v n="$n" -v g="$ghosts" -v t="$t" -v b="$base" -v p="$p" 'BEGIN {
        printf "| 432k strong | %s | %d | %d | %.4f | %.3g | %.2f |\n", l, n, g, t, n / t, b / (p * t) }'
done
# Weak: the 16k reference case on one rank, and twice as long in x (slider and substrate) on two.
read -r t1 g1 n1 < <(one weak 1x1 "$STEPS_WEAK" configs/paper/reference-16k.toml)
read -r t2 g2 n2 < <(one weak 2x1 "$STEPS_WEAK" configs/paper/reference-16k.toml \
    --set 'model.slider_um=[34.2, 17.1, 8.55]' --set 'model.substrate_um=[102.6, 17.1, 8.55]')
awk -v n="$n1" -v g="$g1" -v t="$t1" 'BEGIN {
    printf "| 16k weak | 1x1 | %d | %d | %.4f | %.3g | 1.00 |\n", n, g, t, n / t }'
awk -v n="$n2" -v g="$g2" -v t="$t2" -v b="$t1" 'BEGIN {
    printf "| 32k weak | 2x1 | %d | %d | %.4f | %.3g | %.2f |\n", n, g, t, n / t, b / t }'
