#include <omp.h>

#include <algorithm>
#include <limits>
#include <type_traits>

#include "peak_measures.hpp"

namespace tribosph::bench {
namespace {

#if defined(__AVX512F__)
constexpr int lanes = 8;
#elif defined(__AVX__)
constexpr int lanes = 4;
#else
constexpr int lanes = 2;
#endif

/// One vector register of doubles or of floats (GNU vector extension: the compiler emits
/// vector FMAs).
using DoubleVec = double __attribute__((vector_size(lanes * sizeof(double))));
using FloatVec = float __attribute__((vector_size(lanes * sizeof(double))));
template <class E>
using Vec = std::conditional_t<std::is_same_v<E, float>, FloatVec, DoubleVec>;

/// 12 chains plus the two constants fit in 16 vector registers (AVX2) and cover an FMA
/// latency of 4–6 cycles on 2 FMA pipes.
constexpr int chains = 12;
constexpr long iterations = 100'000'000;

/// Runs the chains x ← a x + b (a < 1, so x stays near b / (1 − a) = 1, never denormal) and
/// returns their sum, so that nothing is optimised away.
template <class E>
double run_chains(double seed) {
    using V = Vec<E>;
    constexpr int width = sizeof(V) / sizeof(E);
    const V a = V{} + E(0.999999);
    const V b = V{} + E(1e-6);
    V x[chains];
    for (int c = 0; c < chains; ++c) x[c] = V{} + static_cast<E>(seed + c);
    for (long i = 0; i < iterations; ++i)
        for (int c = 0; c < chains; ++c) x[c] = x[c] * a + b;
    double sum = 0;
    for (int c = 0; c < chains; ++c)
        for (int l = 0; l < width; ++l) sum += x[c][l];
    return sum;
}

/// The FMA rate of E's vectors with `threads` threads, best of 5.
template <class E>
double gflops(int threads) {
    constexpr double flops_per_iteration = 2.0 * chains * lanes * sizeof(double) / sizeof(E);
    double best = std::numeric_limits<double>::infinity();
    volatile double sink = 0;
    for (int rep = 0; rep < 5; ++rep) {
        double sum = 0;
        const double t0 = omp_get_wtime();
#pragma omp parallel num_threads(threads) reduction(+ : sum)
        sum += run_chains<E>(omp_get_thread_num());
        best = std::min(best, omp_get_wtime() - t0);
        sink = sink + sum;
    }
    return flops_per_iteration * static_cast<double>(iterations) * threads / best / 1e9;
}

}  // namespace

int simd_doubles() {
    return lanes;
}

double fma_gflops(int threads) {
    return gflops<double>(threads);
}

double fma32_gflops(int threads) {
    return gflops<float>(threads);
}

}  // namespace tribosph::bench
