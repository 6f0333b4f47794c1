#pragma once

#include <cstdint>
#include <vector>

#include "forces/force_model.hpp"
#include "neighbors/cell_grid.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {

/// Applies eq. (12) between every particle of the slider's lowest layer and every particle of
/// the substrate's highest layer within range. Each rank holds its own particles of the two
/// layers and gathers, every call, only the other ranks' ones within reach of them (the slider
/// slides, so which these are changes every step; the bounding boxes of each rank's two layers
/// are all it learns of the rest). Every rank computes its pairs in the order of the whole
/// interface (its bottom particles in global-id order, each against the substrate's cells laid
/// out over the whole layer's box), so the forces are the same bits on any number of ranks and
/// threads.
class InterfaceSprings {
  public:
    /// Overwrites rates.f*_int of the owned particles of the two layers (tags.slider_bottom,
    /// tags.substrate_top) with their interface force; returns the number of interacting pairs
    /// (contacts) of the whole interface. Collective.
    std::size_t apply(const ForceModel& model, const particles::ParticleState& state,
                      const particles::ParticleTags& tags, const particles::DerivedFields& derived,
                      particles::Rates& rates,
                      const parallel::Communicator& comm = parallel::Communicator::serial());

  private:
    /// The particles of one layer this rank needs, ordered by global id.
    struct Layer {
        std::vector<std::uint32_t> gid;
        std::vector<std::uint8_t> owned;  ///< 1: this rank's own particle
        std::vector<double> x, y, z, h, fx, fy, fz;
        void resize(std::size_t n);
        std::size_t slot(std::uint32_t g) const;
    };
    /// Fills the two layers (owned particles and the other ranks' ones within reach of them);
    /// returns the reach (the largest interaction range) and sets the frame of the substrate
    /// layer's cells (the whole layer's box). Collective.
    double gather(const ForceModel& m, const particles::ParticleState& s,
                  const particles::ParticleTags& tags, const particles::DerivedFields& d,
                  const parallel::Communicator& comm, neighbors::GridFrame& frame);

    Layer substrate_, slider_;
    neighbors::CellGrid grid_;
};

}  // namespace tribosph::forces
