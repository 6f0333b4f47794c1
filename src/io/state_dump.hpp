#pragma once

#include <cstddef>
#include <filesystem>

#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::io {

/// Writes every particle's body, layer, position, velocity, density, internal energy and
/// deviatoric stress as CSV, one row per particle by global id (used to keep the last good state
/// of a run that went unstable), whole or not at all. `state` and `tags` are this rank's
/// particles, of which it contributes the owned ones. Collective: rank 0 receives the rows of
/// `chunk_rows` global ids at a time from the ranks that own them and writes them, so that no
/// rank holds more than a chunk of the model; a failure to write is thrown on every rank.
void write_state_csv(const std::filesystem::path& file, const particles::ParticleState& state,
                     const particles::ParticleTags& tags, const parallel::Communicator& comm,
                     std::size_t chunk_rows = std::size_t{1} << 14);

}  // namespace tribosph::io
