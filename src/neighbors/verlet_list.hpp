#pragma once

#include <cstdint>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::neighbors {

/// Up to `Cluster::capacity` consecutive particles of one body, one block of 8 global ids and
/// one ownership (local indices first … first + count − 1): the unit the pair loop computes in
/// SIMD lanes, one listed cluster against one particle.
struct Cluster {
    static constexpr std::uint32_t capacity = 8;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    bool owned = true;

    bool full() const { return count == capacity; }
};

/// Two owned full clusters computed in one vector against one particle i: lane l takes member l
/// of `first` where bit l of `first_lanes` is set, else member l of `second`. The lanes of each
/// that the other takes hold members beyond r_list of i at the build (its other lanes may too),
/// so no pair within the cutoff is left out until the next build.
struct PackedPair {
    std::uint32_t first = 0, second = 0;
    std::uint32_t first_lanes = 0;
};

/// Half Verlet list of clusters, built from a cell grid with radius r_list = κ h_max + skin, for
/// a pair loop that visits each pair of owned particles once (Newton's third law).
///
/// All local particles, owned and ghosts, are grouped into clusters of up to 8 that share a
/// body, a block of 8 global ids and their ownership (the lattice is built in Morton order, so
/// a full cluster is a 2 × 2 × 2 cube). Each owned particle i, in cluster C, lists the clusters
/// D with a member within r_list of i (of i's body, or of any body if `cross_body`), in three
/// parts:
/// - pair entries: owned full clusters D after C in the order (slab, index) below; the loop
///   adds each pair to both i and the members of D. Of those with members beyond r_list of i,
///   two whose members within it lie in different lanes share one vector (PackedPair: at 432k
///   19.95 → 16.38 vectors per particle, each distinct pair in 1.30 lanes); the rest have one
///   each;
/// - other entries, each a cluster index: C itself (its members after i, as pairs, if any),
///   owned clusters after C that are not full (as pairs), and ghost clusters (i's side only:
///   the ghost's own rank computes the pair from the other side, so that no sum has to be sent
///   back).
/// Owned clusters before C are left out: the pair is on their list. Both parts are in ascending
/// cluster index, so every sum has an order fixed by the list.
///
/// The owned clusters are sorted into slabs along x of width r_list + the largest x extent of
/// a cluster, so that the clusters on the list of a cluster of slab s lie in slabs s and s + 1:
/// the even slabs can be computed in parallel (each adds only to its own and the next slab),
/// then the odd ones. Along a periodic x the slabs tile [0, L_x), an even number of them, and
/// the first slab is the next one of the last. A slab is computed in its order by one thread, so
/// every sum is the same bits whatever the number of threads.
///
/// Because the particles of one body barely rearrange, the list is rebuilt only when
///   2 d_max + κ (h_max − h_max at build) ≥ skin,
/// with d_max the largest displacement of a particle since the build relative to the mean
/// displacement of its body (the sums never cross bodies, so a body's translation is harmless).
class VerletList {
  public:
    /// Groups the particles into clusters, the owned clusters into slabs, and lists for each
    /// owned particle the clusters of its body (or of any body if `cross_body`) with a member
    /// closer than `kappa_h_max + skin` (minimum images along the axes `periodic` wraps). Reads the
    /// positions, body, gid and owned only.
    void build(const particles::ParticleState& state, const particles::ParticleTags& tags,
               double kappa_h_max, double skin, bool cross_body,
               particles::PeriodicBox periodic = {});

    /// True when some pair now within κ h_max might be missing from the list of any rank
    /// (collective: the same answer on every rank; `kappa_h_max` must be the global one).
    bool needs_rebuild(const particles::ParticleState& state, const particles::ParticleTags& tags,
                       double kappa_h_max,
                       const parallel::Communicator& comm = parallel::Communicator::serial()) const;

    /// All clusters, owned and ghosts, in ascending index.
    std::size_t cluster_count() const { return clusters_.size(); }
    const Cluster& cluster(std::size_t c) const { return clusters_[c]; }
    /// The cluster particle i belongs to.
    std::uint32_t cluster_of(std::size_t i) const { return cluster_of_[i]; }

    /// Slabs of owned clusters: slab s holds the cluster indices [slab_begin(s), slab_end(s)),
    /// ascending.
    std::size_t slab_count() const { return slab_start_.size() - 1; }
    const std::uint32_t* slab_begin(std::size_t s) const {
        return slab_order_.data() + slab_start_[s];
    }
    const std::uint32_t* slab_end(std::size_t s) const {
        return slab_order_.data() + slab_start_[s + 1];
    }
    /// The slabs of one parity (0: even, 1: odd), the most list vectors first: the order in
    /// which threads take them, so that the last one taken is a small one (slabs of one parity
    /// never add to the same sums, so the order does not change a result).
    const std::vector<std::uint32_t>& slabs_by_work(std::size_t parity) const {
        return slabs_by_work_[parity];
    }
    /// The slab of owned cluster c.
    std::uint32_t slab_of(std::size_t c) const { return slab_of_[c]; }
    /// The slab after slab s, the one it adds to besides itself: s + 1, or 0 after the last when
    /// the slabs tile a periodic x (an even number of at least 4 of them).
    std::uint32_t next_slab(std::uint32_t s) const {
        return wrapped_slabs_ && s + 1 == slab_count() ? 0u : s + 1;
    }

    /// Particle i's pair entries: cluster indices (full owned clusters).
    const std::uint32_t* pairs_begin(std::size_t i) const {
        return entries_.data() + offsets_[2 * i];
    }
    const std::uint32_t* pairs_end(std::size_t i) const {
        return entries_.data() + offsets_[2 * i + 1];
    }
    /// Particle i's packed pair entries, by first cluster.
    const PackedPair* packed_begin(std::size_t i) const {
        return packed_.data() + packed_offsets_[i];
    }
    const PackedPair* packed_end(std::size_t i) const {
        return packed_.data() + packed_offsets_[i + 1];
    }
    /// Particle i's other entries: cluster indices (itself, partial owned clusters, ghosts).
    const std::uint32_t* others_begin(std::size_t i) const { return pairs_end(i); }
    const std::uint32_t* others_end(std::size_t i) const {
        return entries_.data() + offsets_[2 * i + 2];
    }

    /// Clusters on all lists, each of a packed entry counted.
    std::size_t total_entries() const { return entries_.size() + 2 * packed_.size(); }
    /// Vectors of all lists: the pair loop computes capacity × this many lane pairs.
    std::size_t vector_entries() const { return entries_.size() + packed_.size(); }
    /// Pair entries of all lists, each cluster of a packed entry counted (each lane pair counts
    /// for both of its particles).
    std::size_t pair_entries() const { return pair_entries_ + 2 * packed_.size(); }
    /// Packed pair entries of all lists.
    std::size_t packed_entries() const { return packed_.size(); }
    std::size_t builds() const { return builds_; }

  private:
    void group_into_clusters(const particles::ParticleTags& tags);
    void sort_into_slabs(const particles::ParticleState& state, double radius,
                         particles::PeriodicBox periodic);
    void order_slabs_by_entries();

    std::vector<Cluster> clusters_;
    std::vector<std::uint32_t> cluster_of_;
    std::vector<std::uint32_t> slab_of_;
    std::vector<std::uint32_t> slab_order_;
    std::vector<std::size_t> slab_start_{0};
    std::vector<std::uint32_t> slabs_by_work_[2];
    bool wrapped_slabs_ = false;  ///< slabs tile a periodic x: the first follows the last
    std::vector<std::size_t> offsets_{0};
    std::vector<std::uint32_t> entries_;
    std::vector<std::size_t> packed_offsets_{0};
    std::vector<PackedPair> packed_;
    std::size_t pair_entries_ = 0;
    std::vector<double> x_build_, y_build_, z_build_;
    double kappa_h_max_build_ = 0;
    double skin_ = 0;
    bool cross_body_ = false;
    std::size_t builds_ = 0;
    CellGrid grid_;
};

}  // namespace tribosph::neighbors
