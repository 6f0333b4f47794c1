#include <omp.h>

#include <algorithm>
#include <limits>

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

/// One vector register of doubles (GNU vector extension: the compiler emits vector FMAs).
using Vec = double __attribute__((vector_size(lanes * sizeof(double))));

/// 12 chains plus the two constants fit in 16 vector registers (AVX2) and cover an FMA
/// latency of 4–6 cycles on 2 FMA pipes.
constexpr int chains = 12;
constexpr long iterations = 100'000'000;
constexpr double flops_per_iteration = 2.0 * chains * lanes;

/// Runs the chains x ← a x + b (a < 1, so x stays near b / (1 − a) = 1, never denormal) and
/// returns their sum, so that nothing is optimised away.
double run_chains(double seed) {
    const Vec a = Vec{} + 0.999999;
    const Vec b = Vec{} + 1e-6;
    Vec x[chains];
    for (int c = 0; c < chains; ++c) x[c] = Vec{} + (seed + c);
    for (long i = 0; i < iterations; ++i)
        for (int c = 0; c < chains; ++c) x[c] = x[c] * a + b;
    double sum = 0;
    for (int c = 0; c < chains; ++c)
        for (int l = 0; l < lanes; ++l) sum += x[c][l];
    return sum;
}

}  // namespace

int simd_doubles() {
    return lanes;
}

double fma_gflops(int threads) {
    double best = std::numeric_limits<double>::infinity();
    volatile double sink = 0;
    for (int rep = 0; rep < 5; ++rep) {
        double sum = 0;
        const double t0 = omp_get_wtime();
#pragma omp parallel num_threads(threads) reduction(+ : sum)
        sum += run_chains(omp_get_thread_num());
        best = std::min(best, omp_get_wtime() - t0);
        sink = sink + sum;
    }
    return flops_per_iteration * static_cast<double>(iterations) * threads / best / 1e9;
}

}  // namespace tribosph::bench
