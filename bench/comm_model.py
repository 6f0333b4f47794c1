#!/usr/bin/env python3
"""Projection of the MPI communication per step (BENCHMARKS.md: MPI) for x slabs.

Reads the lattice of `tribosph model CONFIG --json --set model.n_l=N` and models, per rank and
step: the ghost copies (GHOST_PLANES lattice planes on each side of a slab and body, the 3 planes
of the list radius 3.05 h0 = 3.68 a_CG; measured: 4 800 ghosts for 16k on 3 ranks) times the 14
evolved fields, plus the allgather of both interface layers (6 numbers per particle). Time
per step = compute (the measured one-rank step time scaled to the rank's share) + the volume
through the node's network link. It is a projection from stated assumptions, not a measurement.

  bench/comm_model.py --n-l 250 --ranks 64 --ranks-per-node 8 --step-s-432k 0.25
"""
import argparse
import json
import subprocess

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--bin", default="build/tribosph")
p.add_argument("--config", default="configs/paper/reference-16k.toml")
p.add_argument("--n-l", type=int, default=250)
p.add_argument("--ranks", type=int, default=64)
p.add_argument("--ranks-per-node", type=int, default=8)
p.add_argument("--step-s-432k", type=float, default=0.25,
               help="measured seconds per step of 432 000 particles on one rank's cores")
p.add_argument("--link-GB-s", type=float, default=12.5, help="network per node (100 Gb/s)")
p.add_argument("--copy-GB-s", type=float, default=5.0, help="pack/unpack per rank")
p.add_argument("--ghost-planes", type=int, default=3)
a = p.parse_args()

m = json.loads(subprocess.run([a.bin, "model", a.config, "--json", "--set",
                               f"model.n_l={a.n_l}"], check=True, capture_output=True).stdout)
sub, sl = m["substrate_cells"], m["slider_cells"]
n = m["n_cg"]
owned = n / a.ranks
planes_per_rank = min(sub[0], sl[0]) / a.ranks
plane = sub[1] * sub[2] + sl[1] * sl[2]  # one x plane of each body
ghosts = 2 * a.ghost_planes * plane  # an interior rank: both sides, both bodies
halo_bytes = ghosts * 14 * 8
interface = m["n_f"] + m["n_substrate_top"]
interface_bytes = interface * 6 * 8
compute = a.step_s_432k * owned / 432000
node_bytes = a.ranks_per_node * (halo_bytes + interface_bytes)
comm = node_bytes / (a.link_GB_s * 1e9) + (halo_bytes + interface_bytes) / (a.copy_GB_s * 1e9)
print(f"N_l = {a.n_l}: {n} particles, {a.ranks} ranks ({a.ranks_per_node} per node)")
print(f"owned per rank {owned:.0f}; thinnest slab {planes_per_rank:.2f} x planes "
      f"(needs >= {a.ghost_planes} for nearest-neighbour halos)")
print(f"ghosts per interior rank {ghosts:.0f} ({ghosts / owned:.0%} of owned): "
      f"{halo_bytes / 1e6:.1f} MB per step")
print(f"interface layers gathered on every rank: {interface} particles, "
      f"{interface_bytes / 1e6:.1f} MB per step")
print(f"compute {compute * 1e3:.0f} ms, communication {comm * 1e3:.0f} ms per step "
      f"-> projected parallel efficiency {compute / (compute + comm):.2f}")
