#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tribosph::particles {

/// Particle loops run threaded only from this many particles on: below it, the cost of
/// starting a parallel region exceeds the work (results do not depend on it).
inline constexpr std::size_t parallel_threshold = 2048;

/// The calling thread's number and the team's size (0 and 1 outside a parallel region).
inline std::size_t thread_index() {
#ifdef _OPENMP
    return static_cast<std::size_t>(omp_get_thread_num());
#else
    return 0;
#endif
}
inline std::size_t team_size() {
#ifdef _OPENMP
    return static_cast<std::size_t>(omp_get_num_threads());
#else
    return 1;
#endif
}

/// The calling thread's contiguous share [first, last) of n items (the whole outside a
/// parallel region): the same for a given thread count, so that what a thread sums over its
/// share does not depend on the schedule.
inline std::pair<std::size_t, std::size_t> thread_share(std::size_t n) {
    const std::size_t t = thread_index(), threads = team_size();
    return {n * t / threads, n * (t + 1) / threads};
}

/// `part(first, last)` of each thread's share of n items, in the threads' order (one part
/// below parallel_threshold): partial sums whose order does not depend on the schedule.
template <class Part, class F>
std::vector<Part> parts_by_thread_share(std::size_t n, F&& part) {
    std::vector<Part> parts;
#pragma omp parallel if (n >= parallel_threshold)
    {
#pragma omp single
        parts.resize(team_size());
        const auto [first, last] = thread_share(n);
        parts[thread_index()] = part(first, last);
    }
    return parts;
}

}  // namespace tribosph::particles
