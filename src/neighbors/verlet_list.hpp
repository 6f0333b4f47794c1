#pragma once

#include <cstdint>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::neighbors {

/// Full Verlet list (each pair appears in the lists of both particles) in CSR form, built from
/// a cell grid with radius r_list = κ h_max + skin. Because the particles of one body barely
/// rearrange, the list is rebuilt only when
///   2 d_max + κ (h_max − h_max at build) ≥ skin,
/// with d_max the largest displacement of a particle since the build relative to the mean
/// displacement of its body (the sums never cross bodies, so a body's translation is harmless).
class VerletList {
  public:
    /// Lists, for every owned particle (tags.owned), the others of the same body (or of any
    /// body if `cross_body`), owned or ghosts, closer than `kappa_h_max + skin` (minimum image
    /// in y when `periodic`). Ghosts get empty lists. Neighbour order is fixed (ascending
    /// index, which is ascending global id).
    void build(const particles::ParticleState& state, const particles::ParticleTags& tags,
               double kappa_h_max, double skin, bool cross_body,
               particles::PeriodicY periodic = {});

    /// True when some pair now within κ h_max might be missing from the list of any rank
    /// (collective: the same answer on every rank; `kappa_h_max` must be the global one).
    bool needs_rebuild(const particles::ParticleState& state, const particles::ParticleTags& tags,
                       double kappa_h_max,
                       const parallel::Communicator& comm = parallel::Communicator::serial()) const;

    const std::uint32_t* begin(std::size_t i) const { return indices_.data() + offsets_[i]; }
    const std::uint32_t* end(std::size_t i) const { return indices_.data() + offsets_[i + 1]; }
    std::size_t total_entries() const { return indices_.size(); }
    std::size_t builds() const { return builds_; }

  private:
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
