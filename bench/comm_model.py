#!/usr/bin/python3
"""Projection of memory and communication per rank for the x-y grid (docs/performance-history.md: MPI).

For each rank count P it asks `tribosph model CONFIG --set model.n_l=N --ranks P --json` for
the estimated peak memory of the largest rank and its particles (owned and ghosts: the largest
block of each body with its halo in the grid the run would choose, parallel::choose_grid), and
models per rank and step (the staggered step, two pair passes):

- halo: the ghosts x (14 state fields before the first pass + 8 updated ones, rho, u and S,
  before the second) x 8 B, to and from the up to 8 neighbouring blocks of the grid;
- interface: the rank's share of both interface layers (N_f + substrate top layer) / P, sent
  to the 4 blocks of the other layer its own overlaps (a 2 x 2 worst case), 4 numbers each way
  (x, y, z, h out; the force back), plus an allgather of 13 numbers per rank (the layers' boxes);
- latency: 2 exchanges x 8 neighbours + 2 x 4 interface messages + the allgather and ~10
  allreduces of the observables and checks, each log2(P) latencies deep.

Time per step = compute (the measured one-rank 432k step scaled to the rank's owned particles)
+ the bytes of all ranks of a node through its network link + each rank's pack/unpack copy +
the latencies. It is a projection from these stated assumptions, not a measurement. The memory
column is the estimator's (docs/mpi.md: Memory; measured up to 3.46 M particles and 8 ranks); "fits"
says whether the node's ranks (ranks per node, or P if fewer) fit in the node's memory.

  bench/comm_model.py --n-l 250 --n-l 100 --ranks 64 --ranks 4096 --step-s-432k 0.12
"""
import argparse
import json
import math
import subprocess

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--bin", default="build/tribosph")
p.add_argument("--config", default="configs/paper/reference-432k.toml")
p.add_argument("--n-l", type=int, action="append", help="CG levels (default 250 and 100)")
p.add_argument("--ranks", type=int, action="append",
               help="rank counts (default 1, 2, 4, ... 4096)")
p.add_argument("--ranks-per-node", type=int, default=16)
p.add_argument("--node-GB", type=float, default=256.0, help="memory per node [GB]")
p.add_argument("--step-s-432k", type=float, default=0.12,
               help="seconds per step of 432 000 particles on one rank's cores")
p.add_argument("--link-GB-s", type=float, default=12.5, help="network per node (100 Gb/s)")
p.add_argument("--copy-GB-s", type=float, default=5.0, help="pack/unpack per rank")
p.add_argument("--latency-us", type=float, default=2.0, help="per message")
a = p.parse_args()
levels = a.n_l or [250, 100]
rank_counts = a.ranks or [2 ** k for k in range(13)]


def model(n_l, ranks):
    out = subprocess.run([a.bin, "model", a.config, "--json", "--ranks", str(ranks), "--set",
                          f"model.n_l={n_l}"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


print(f"assumptions: {a.ranks_per_node} ranks per node, {a.node_GB:g} GB per node, "
      f"{a.step_s_432k:g} s per 432k step on one rank, {a.link_GB_s:g} GB/s per node, "
      f"{a.copy_GB_s:g} GB/s copy, {a.latency_us:g} us per message")
for n_l in levels:
    first = model(n_l, 1)
    n = first["n_cg"]
    interface = first["n_f"] + first["n_substrate_top"]
    print(f"\nN_l = {n_l}: {n} particles; one rank would need "
          f"{first['memory_per_rank_bytes'] / 1e9:.1f} GB")
    print(f"{'ranks':>6s} {'owned':>10s} {'ghosts':>10s} {'ghost/own':>9s} {'GB/rank':>8s} "
          f"{'GB/node':>8s} {'fits':>4s} {'halo MB':>8s} {'intf MB':>8s} {'compute ms':>10s} "
          f"{'comm ms':>8s} {'efficiency':>10s}")
    smallest_fitting = None
    for ranks in rank_counts:
        m = model(n_l, ranks)
        owned = n / ranks
        ghosts = max(m["particles_per_rank"] - owned, 0.0) if ranks > 1 else 0.0
        per_rank = m["memory_per_rank_bytes"] / 1e9
        per_node = per_rank * min(ranks, a.ranks_per_node)
        fits = per_node <= a.node_GB
        if fits and smallest_fitting is None:
            smallest_fitting = ranks
        halo = ghosts * (14 + 8) * 8 * 2  # received and sent
        layer = interface / ranks if ranks > 1 else 0.0
        intf = layer * 4 * (4 + 4) * 8 + 13 * 8 * ranks
        compute = a.step_s_432k * owned / 432000
        messages = 2 * 8 + 2 * 4 if ranks > 1 else 0
        collectives = 11 * math.ceil(math.log2(ranks)) if ranks > 1 else 0
        per_rank_bytes = halo + intf
        comm = (min(ranks, a.ranks_per_node) * per_rank_bytes / (a.link_GB_s * 1e9) +
                per_rank_bytes / (a.copy_GB_s * 1e9) +
                (messages + collectives) * a.latency_us * 1e-6)
        print(f"{ranks:6d} {owned:10.0f} {ghosts:10.0f} {ghosts / owned:9.2f} {per_rank:8.2f} "
              f"{per_node:8.1f} {'yes' if fits else 'no':>4s} {halo / 1e6:8.1f} "
              f"{intf / 1e6:8.2f} {compute * 1e3:10.1f} {comm * 1e3:8.1f} "
              f"{compute / (compute + comm):10.2f}")
    print(f"smallest rank count whose nodes fit in {a.node_GB:g} GB: "
          f"{smallest_fitting if smallest_fitting else 'none of those tried'}")
