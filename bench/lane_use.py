#!/usr/bin/python3
"""Lane use of pair-loop layouts on the ideal simple-cubic CG lattice (lengths in a_CG).

The pair loop computes the particles of a cluster (2 x 2 x 2 = 8: tribosph's) in the 8 lanes of
a vector. This counts, for an interior cluster, the lane-pairs each layout computes against the
pairs the physics needs (n̄ neighbours within the cutoff kappa h0 per particle); a cluster of 4
(--cluster 2x2x1) fills the 8 lanes with two listed particles at a time:

  i-cluster lists (tribosph's until 2026-12-13): one list per cluster, every particle within
      r_list of a member; each pair is computed from both sides: lane use = n̄ / (list entries
      per cluster).
  cluster-pair lists with Newton's third law: every J cluster with a member pair within r_list,
      each unordered cluster pair once (64 lane-pairs), each particle pair once:
      lane use = (8 n̄ / 2) / (64 · J clusters / 2).
  half lists (tribosph's, 2 x 2 x 2 only): each particle against the clusters after its own,
      each pair once, with and without packed entries (two clusters to a vector).

Defaults are those of the reference cases (`tribosph model`: h0 / a_CG = 1.2077, kappa = 3,
neighbors.skin_h = 0.05).
"""
import argparse
import itertools

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--h0-over-a", type=float, default=0.344187 / 0.285,
                        help="h0 / a_CG (tribosph model: 0.344187 um / 0.285 um at N_l = 1000)")
    parser.add_argument("--kappa", type=float, default=3.0, help="cutoff in units of h0")
    parser.add_argument("--skin-h", type=float, default=0.05, help="Verlet skin in units of h0")
    parser.add_argument("--cluster", default="2x2x2",
                        help="cluster shape in lattice sites, 8 or 4 of them (default 2x2x2)")
    args = parser.parse_args()
    try:
        shape = [int(n) for n in args.cluster.split("x")]
    except ValueError:
        shape = []
    if len(shape) != 3 or min(shape) < 1 or np.prod(shape) not in (4, 8):
        parser.error(f"--cluster {args.cluster!r}: expected AxBxC with A*B*C = 8 or 4")
    r_cut = args.kappa * args.h0_over_a
    r_list = (args.kappa + args.skin_h) * args.h0_over_a

    members = np.array(list(itertools.product(*(range(n) for n in shape))), float)
    reach = int(np.ceil(r_list)) + 2
    span = range(-reach, reach + 2)
    sites = np.array(list(itertools.product(span, repeat=3)), float)
    d = np.linalg.norm(members[:, None, :] - sites[None, :, :], axis=2)
    n_bar = ((d < r_cut) & (d > 0)).sum() / len(members)
    entries = (d < r_list).any(axis=0).sum()

    offsets = [range(-n * (reach // n + 1), n * (reach // n + 2), n) for n in shape]
    j_clusters = 0
    for shift in itertools.product(*offsets):
        dd = np.linalg.norm(members[:, None, :] - (members + shift)[None, :, :], axis=2)
        j_clusters += bool((dd < r_list).any())

    print(f"cutoff {r_cut:.4f} a_CG, list radius {r_list:.4f} a_CG, n̄ = {n_bar:.0f}")
    # A vector of 8 lanes takes a cluster of 8 against one listed particle or a cluster of 4
    # against two: either way size × entries lane-pairs per cluster, `entries` per particle.
    lane_pairs = entries
    print(f"i-cluster lists: {entries} entries per cluster, lane use {n_bar / lane_pairs:.3f} "
          f"(each pair from both sides: {2 * lane_pairs / n_bar:.2f} lane-pairs per distinct pair)")
    # Newton 3: each unordered cluster pair once, size² lane-pairs, for size·n̄/2 distinct pairs
    # per cluster: (size² · J/2) / (size · n̄/2).
    size = len(members)
    per_distinct = size * j_clusters / n_bar
    print(f"cluster pairs, Newton 3: {j_clusters} J clusters per cluster, lane use "
          f"{1 / per_distinct:.3f} ({per_distinct:.2f} lane-pairs per distinct pair)")
    if size == 8:
        half_list(members, shape, r_list, n_bar)


def morton(c):
    """Morton index of non-negative block coordinates (the lattice's cluster order)."""
    return sum(((int(c[k]) >> b) & 1) << (3 * b + k) for b in range(10) for k in range(3))


def half_list(members, shape, r_list, n_bar):
    """tribosph's lists (neighbors::VerletList): each particle against the clusters after its
    own in (x slab, index) order, slabs r_list + a cluster's extent wide, each pair once; the
    partial ones (members beyond r_list) two to a vector where their members within it lie in
    different lanes, paired as the list pairs them (most members within first, each with the
    first later one in that order that fits). Averages over the members of 3 x 3 x 3 interior
    clusters."""
    width = r_list + max(shape) - 1
    key = lambda c: (int(c[0] * shape[0] // width), morton(c))
    entries = full = vectors = 0
    count = 0
    for home in itertools.product(range(8, 11), repeat=3):
        for m in members:
            p = m + np.array(home) * shape
            lanes = []
            span = [range(home[k] - 3, home[k] + 4) for k in range(3)]
            for c in itertools.product(*span):
                if key(c) <= key(home):
                    continue
                d = np.linalg.norm(members + np.array(c) * shape - p, axis=1)
                mask = sum(1 << k for k, near in enumerate(d < r_list) if near)
                if mask:
                    lanes.append(mask)
            partial = sorted((x for x in lanes if x != 255), key=lambda x: -bin(x).count("1"))
            paired = [False] * len(partial)
            packs = 0
            for a in range(len(partial)):
                if paired[a]:
                    continue
                for b in range(a + 1, len(partial)):
                    if not paired[b] and partial[a] & partial[b] == 0:
                        paired[a] = paired[b] = True
                        packs += 1
                        break
            entries += len(lanes)
            full += len(lanes) - len(partial)
            vectors += len(lanes) - packs
            count += 1
    # the distinct pairs of a particle: half its neighbours, less its own cluster's (computed
    # in a vector of their own)
    own = (len(members) - 1) / 2
    print(f"half lists: {entries / count:.1f} clusters per particle, {full / count:.1f} of them "
          f"with all 8 members within r_list; packed {vectors / count:.1f} vectors "
          f"({8 * vectors / count / (n_bar / 2 - own):.2f} lane-pairs per distinct pair "
          f"outside the own cluster, {8 * entries / count / (n_bar / 2 - own):.2f} unpacked)")


if __name__ == "__main__":
    main()
