#pragma once

#include <filesystem>

#include "particles/particle_state.hpp"

namespace tribosph::io {

/// Writes every particle's body, layer, position, velocity, density, internal energy and
/// deviatoric stress as CSV (used to keep the last good state of a run that went unstable).
void write_state_csv(const std::filesystem::path& file, const particles::ParticleState& state,
                     const particles::ParticleTags& tags);

}  // namespace tribosph::io
