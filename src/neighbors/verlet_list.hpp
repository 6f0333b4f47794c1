#pragma once

#include <cstdint>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::neighbors {

/// Up to `Cluster::capacity` consecutive owned particles of one body (local indices first …
/// first + count − 1): the i side of the pair loop, computed together in SIMD lanes.
struct Cluster {
    static constexpr std::uint32_t capacity = 8;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
};

/// Cluster Verlet list in CSR form, built from a cell grid with radius r_list = κ h_max + skin.
/// The owned particles are grouped into clusters of up to 8 that share a body and a block of 8
/// global ids (the lattice is built in Morton order, so such a block is a 2 × 2 × 2 cube); a
/// cluster's list holds every particle within r_list of any of its members (owned or ghosts,
/// the members themselves included, each once, in ascending index = ascending global id). The
/// pair loop computes each member against the whole list; pairs beyond the cutoff give exact
/// zeros, so particle i's sums are the same bits whatever cluster it is in. Because the
/// particles of one body barely rearrange, the list is rebuilt only when
///   2 d_max + κ (h_max − h_max at build) ≥ skin,
/// with d_max the largest displacement of a particle since the build relative to the mean
/// displacement of its body (the sums never cross bodies, so a body's translation is harmless).
class VerletList {
  public:
    /// Groups the owned particles (tags.owned) into clusters and lists, for each cluster, the
    /// particles of its body (or of any body if `cross_body`), owned or ghosts, closer than
    /// `kappa_h_max + skin` to one of its members (minimum image in y when `periodic`).
    void build(const particles::ParticleState& state, const particles::ParticleTags& tags,
               double kappa_h_max, double skin, bool cross_body,
               particles::PeriodicY periodic = {});

    /// True when some pair now within κ h_max might be missing from the list of any rank
    /// (collective: the same answer on every rank; `kappa_h_max` must be the global one).
    bool needs_rebuild(const particles::ParticleState& state, const particles::ParticleTags& tags,
                       double kappa_h_max,
                       const parallel::Communicator& comm = parallel::Communicator::serial()) const;

    std::size_t cluster_count() const { return clusters_.size(); }
    const Cluster& cluster(std::size_t c) const { return clusters_[c]; }
    /// The list of cluster c.
    const std::uint32_t* begin(std::size_t c) const { return indices_.data() + offsets_[c]; }
    const std::uint32_t* end(std::size_t c) const { return indices_.data() + offsets_[c + 1]; }
    /// Entries of all lists; the pair loop computes capacity × this many pairs.
    std::size_t total_entries() const { return indices_.size(); }
    std::size_t builds() const { return builds_; }

  private:
    void group_into_clusters(const particles::ParticleTags& tags);

    std::vector<Cluster> clusters_;
    std::vector<std::size_t> offsets_;
    std::vector<std::uint32_t> indices_;
    std::vector<double> x_build_, y_build_, z_build_;
    double kappa_h_max_build_ = 0;
    double skin_ = 0;
    bool cross_body_ = false;
    std::size_t builds_ = 0;
    CellGrid grid_;
};

}  // namespace tribosph::neighbors
