#pragma once

#include <cstddef>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace tribosph::particles {

/// Particle loops run threaded only from this many particles on: below it, the cost of
/// starting a parallel region exceeds the work (results do not depend on it).
inline constexpr std::size_t parallel_threshold = 2048;

/// The threads of the current parallel region, and this thread's index in it (1 and 0 outside
/// one, or without OpenMP).
inline std::size_t team_size() {
#ifdef _OPENMP
    return static_cast<std::size_t>(omp_get_num_threads());
#else
    return 1;
#endif
}
inline std::size_t team_index() {
#ifdef _OPENMP
    return static_cast<std::size_t>(omp_get_thread_num());
#else
    return 0;
#endif
}

}  // namespace tribosph::particles
