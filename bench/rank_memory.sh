#!/bin/sh
# Peak resident memory (VmHWM) of every rank of `mpirun -np RANKS tribosph ARGS`, before the
# end-of-run checkpoint and with it (BENCHMARKS.md: Scaling over ranks; docs/performance-history.md: Memory per rank). Each rank runs under
# gdb in batch mode, which reads the rank's /proc/PID/status when the run enters
# RunOutputs::write_checkpoint (the writers' gather to rank 0 comes next; with
# run.checkpoint_every > 0 the first checkpoint counts) and when MpiSession ends (after the
# checkpoint and the summary). Prints one line per rank, in MiB; LOGDIR keeps gdb's log.
#
#   nice bench/rank_memory.sh 4 /tmp/mem4 run configs/paper/reference-432k.toml --out /tmp/r4 \
#       --force --quiet --set model.n_l=500 --set run.steps=2 --set run.threads=1
#   nice bench/rank_memory.sh 4 /tmp/mem4r run --restart /tmp/r4 --quiet --set run.steps=4
set -eu
RANKS=$1
DIR=$2
shift 2  # the rest: tribosph's arguments
BIN=${BIN:-build/tribosph}
mkdir -p "$DIR"
rm -f "$DIR"/rank*.txt
cat > "$DIR/rss.py" <<'PY'
import os
import gdb

rank = os.environ.get("OMPI_COMM_WORLD_RANK", "0")
out = open(os.path.join(os.environ["RSS_DIR"], "rank%s.txt" % rank), "w")


def vm_hwm_kb():
    with open("/proc/%d/status" % gdb.selected_inferior().pid) as status:
        for line in status:
            if line.startswith("VmHWM"):
                return int(line.split()[1])


class Mark(gdb.Breakpoint):
    """Writes VmHWM when `spec` is first reached, and lets the run go on."""

    def __init__(self, spec, label):
        super().__init__(spec, internal=True)
        self.label = label

    def stop(self):
        out.write("%s %d\n" % (self.label, vm_hwm_kb()))
        out.flush()
        self.enabled = False
        return False


gdb.execute("set pagination off")
Mark("tribosph::app::RunOutputs::write_checkpoint", "before_checkpoint")
Mark("tribosph::parallel::MpiSession::~MpiSession", "at_exit")
gdb.execute("run")
PY
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 RSS_DIR="$DIR"
mpirun --oversubscribe -np "$RANKS" -x RSS_DIR \
    gdb -q -batch -x "$DIR/rss.py" --args "$BIN" "$@" > "$DIR/gdb.log" 2>&1
r=0
while [ "$r" -lt "$RANKS" ]; do
    awk -v r="$r" '{kb[$1] = $2} END {printf "rank %d: %.0f MiB before the end checkpoint, %.0f MiB peak\n", r, kb["before_checkpoint"] / 1024, kb["at_exit"] / 1024}' "$DIR/rank$r.txt"
    r=$((r + 1))
done
