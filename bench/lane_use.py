#!/usr/bin/python3
"""Lane use of pair-loop layouts on the ideal simple-cubic CG lattice (lengths in a_CG).

The pair loop computes the particles of a cluster (2 x 2 x 2 = 8: tribosph's) in the 8 lanes of
a vector. This counts, for an interior cluster, the lane-pairs each layout computes against the
pairs the physics needs (n̄ neighbours within the cutoff kappa h0 per particle); a cluster of 4
(--cluster 2x2x1) fills the 8 lanes with two listed particles at a time:

  i-cluster lists (tribosph's): one list per cluster, every particle within r_list of a member;
      each pair is computed from both sides: lane use = n̄ / (list entries per cluster).
  cluster-pair lists with Newton's third law: every J cluster with a member pair within r_list,
      each unordered cluster pair once (64 lane-pairs), each particle pair once:
      lane use = (8 n̄ / 2) / (64 · J clusters / 2).

Defaults are those of the reference cases (`tribosph model`: h0 / a_CG = 1.2077, kappa = 3,
neighbors.skin_h = 0.05).
"""
import argparse
import itertools

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--h0-over-a", type=float, default=0.344187 / 0.285)
    parser.add_argument("--kappa", type=float, default=3.0)
    parser.add_argument("--skin-h", type=float, default=0.05)
    parser.add_argument("--cluster", default="2x2x2", help="cluster shape in lattice sites")
    args = parser.parse_args()
    r_cut = args.kappa * args.h0_over_a
    r_list = (args.kappa + args.skin_h) * args.h0_over_a

    shape = [int(n) for n in args.cluster.split("x")]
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
    lane_pairs = entries  # per particle: entries × size / 8 vectors of 8 lanes, over size
    print(f"i-cluster lists: {entries} entries per cluster, lane use {n_bar / lane_pairs:.3f} "
          f"(each pair from both sides: {2 * lane_pairs / n_bar:.2f} lane-pairs per distinct pair)")
    size = len(members)
    per_distinct = size * size * j_clusters / (size * n_bar)
    print(f"cluster pairs, Newton 3: {j_clusters} J clusters per cluster, lane use "
          f"{1 / per_distinct:.3f} ({per_distinct:.2f} lane-pairs per distinct pair)")


if __name__ == "__main__":
    main()
