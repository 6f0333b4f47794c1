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
template <class E>
std::vector<E> arguments(double offset) {
    std::vector<E> x(per_thread);
    for (std::size_t k = 0; k < per_thread; ++k)
        x[k] = static_cast<E>(-9.0 * (static_cast<double>(k) + offset) /
                              static_cast<double>(per_thread));
    return x;
}

/// Sums exp over x[0, per_thread) `sweeps` times, 8 arguments at a time in the pair loop's
/// vectors (sph::Lanes: its table of 2^(j/16) is one permute there, where a loop of scalar
/// calls would gather), into two sums so that no addition waits for the one before. The empty
/// asm hides from the compiler that x stays the same, so that every sweep rereads the array
/// and none is folded into another.
/// V = sph::Lanes (the double pass) or sph::WideFloatLanes (16 floats, the mixed pass).
template <class V, class E>
double sweep_exps(const E* x) {
    constexpr std::size_t width = sizeof(V) / sizeof(E);
    static_assert(per_thread % (2 * width) == 0);
    V even{}, odd{};
    for (long s = 0; s < sweeps; ++s) {
        __asm__ volatile("" : "+r"(x) : : "memory");
        for (std::size_t k = 0; k < per_thread; k += 2 * width) {
            V a, b;
            std::memcpy(&a, x + k, sizeof a);
            std::memcpy(&b, x + k + width, sizeof b);
            even += sph::fast_exp_unclamped(a);
            odd += sph::fast_exp_unclamped(b);
        }
    }
    double sum = 0;
    for (std::size_t l = 0; l < width; ++l) sum += even[l] + odd[l];
    return sum;
}

template <class V, class E>
double exp_time_ns(int threads) {
    double best = std::numeric_limits<double>::infinity();
    volatile double sink = 0;
    for (int rep = 0; rep < 5; ++rep) {
        double sum = 0;
        double elapsed = 0;
#pragma omp parallel num_threads(threads) reduction(+ : sum)
        {
            const std::vector<E> x = arguments<E>(0.5 / (1 + omp_get_thread_num()));
#pragma omp barrier
#pragma omp single
            elapsed = -omp_get_wtime();  // the implied barrier starts all threads together
            sum += sweep_exps<V>(x.data());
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

}  // namespace

double exp_ns(int threads) {
    return exp_time_ns<sph::Lanes, double>(threads);
}

double exp32_ns(int threads) {
    return exp_time_ns<sph::WideFloatLanes, float>(threads);
}

}  // namespace tribosph::bench
