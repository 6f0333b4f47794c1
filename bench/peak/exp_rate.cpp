#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include "peak_measures.hpp"
#include "sph/fast_exp.hpp"

namespace tribosph::bench {
namespace {

constexpr std::size_t per_thread = 16384;  // 128 KiB of arguments: L2-resident
constexpr long sweeps = 5000;

/// Arguments spread over [−9, 0] (−q² inside the cutoff κ = 3), shifted by `offset` / n.
std::vector<double> arguments(double offset) {
    std::vector<double> x(per_thread);
    for (std::size_t k = 0; k < per_thread; ++k)
        x[k] = -9.0 * (static_cast<double>(k) + offset) / static_cast<double>(per_thread);
    return x;
}

/// Sums exp over x[0, per_thread) `sweeps` times, 8 arguments at a time in the pair loop's
/// vectors (sph::Lanes: its table of 2^(j/16) is one permute there, where a loop of scalar
/// calls would gather), into two sums so that no addition waits for the one before. The empty
/// asm hides from the compiler that x stays the same, so that every sweep rereads the array
/// and none is folded into another.
double sweep_exps(const double* x) {
    static_assert(per_thread % (2 * sph::lane_count) == 0);
    sph::Lanes even{}, odd{};
    for (long s = 0; s < sweeps; ++s) {
        __asm__ volatile("" : "+r"(x) : : "memory");
        for (std::size_t k = 0; k < per_thread; k += 2 * sph::lane_count) {
            sph::Lanes a, b;
            std::memcpy(&a, x + k, sizeof a);
            std::memcpy(&b, x + k + sph::lane_count, sizeof b);
            even += sph::fast_exp_unclamped(a);
            odd += sph::fast_exp_unclamped(b);
        }
    }
    double sum = 0;
    for (std::size_t l = 0; l < sph::lane_count; ++l) sum += even[l] + odd[l];
    return sum;
}

}  // namespace

double exp_ns(int threads) {
    double best = std::numeric_limits<double>::infinity();
    volatile double sink = 0;
    for (int rep = 0; rep < 5; ++rep) {
        double sum = 0;
        double elapsed = 0;
#pragma omp parallel num_threads(threads) reduction(+ : sum)
        {
            const std::vector<double> x = arguments(0.5 / (1 + omp_get_thread_num()));
#pragma omp barrier
#pragma omp single
            elapsed = -omp_get_wtime();  // the implied barrier starts all threads together
            sum += sweep_exps(x.data());
#pragma omp barrier
#pragma omp single
            elapsed += omp_get_wtime();
        }
        best = std::min(best, elapsed);
        sink = sink + sum;
    }
    const double exps = static_cast<double>(per_thread) * static_cast<double>(sweeps) * threads;
    return best / exps * 1e9;
}

}  // namespace tribosph::bench
