#pragma once

#include <cstddef>

namespace tribosph::particles {

/// Particle loops run threaded only from this many particles on: below it, the cost of
/// starting a parallel region exceeds the work (results do not depend on it).
inline constexpr std::size_t parallel_threshold = 2048;

}  // namespace tribosph::particles
