#pragma once

#include <cstdint>
#include <vector>

#include "forces/force_model.hpp"
#include "neighbors/cell_grid.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {

/// Applies eq. (12) between every particle of the slider's lowest layer and every particle of
/// the substrate's highest layer within range. The two layers are small (N_f particles each),
/// so every rank gathers both whole (position and h, ordered by global id) and computes all
/// their pairs in the same order: the forces are the same bits on any number of ranks and
/// threads. The substrate layer is re-binned each call (the slider slides, so these pairs
/// change every step).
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
    /// One layer, whole, ordered by global id.
    struct Layer {
        std::vector<std::uint32_t> gid;
        std::vector<double> x, y, z, h, fx, fy, fz;
        void resize(std::size_t n);
        std::size_t slot(std::uint32_t g) const;
    };
    void gather(const particles::ParticleState& s, const particles::ParticleTags& tags,
                const particles::DerivedFields& d, const parallel::Communicator& comm);

    Layer substrate_, slider_;
    neighbors::CellGrid grid_;
};

}  // namespace tribosph::forces
