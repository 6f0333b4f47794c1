#pragma once

#include "forces/force_model.hpp"
#include "neighbors/cell_grid.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {

/// Applies eq. (12) between every particle of the slider's lowest layer and every particle of
/// the substrate's highest layer within range. The substrate layer is re-binned each call
/// (the slider slides, so these pairs change every step; the layers are small).
class InterfaceSprings {
  public:
    /// Overwrites rates.f*_int with the interface force on each particle; returns the number of
    /// interacting pairs (contacts). Serial, so the result is independent of the thread count.
    std::size_t apply(const ForceModel& model, const particles::ParticleState& state,
                      const particles::ParticleTags& tags, const particles::DerivedFields& derived,
                      particles::Rates& rates);

  private:
    neighbors::CellGrid grid_;
};

}  // namespace tribosph::forces
