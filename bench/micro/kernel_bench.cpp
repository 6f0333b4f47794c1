// Throughput of the super-Gaussian kernel (4), W and the gradient factor (dW/dr)/r, evaluated
// over an L1-resident array in a SIMD loop, as the pair loop of compute_sph_rates does.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/kernel.hpp"
#include "sph/simd_dispatch.hpp"

namespace tribosph::bench {
namespace {

using sph::SuperGaussianKernel;

constexpr std::size_t n_values = 2048;  // 2 × 16 KiB: input and output stay in L1
constexpr double h = 1.0;               // the cost does not depend on the length scale
constexpr double kappa = 3.0;           // sph.cutoff_h: r spans [0, κ h)

TRIBOSPH_TARGET_CLONES void value_loop(const double* r, double* out, std::size_t n) {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) out[k] = SuperGaussianKernel::value(r[k], h);
}

TRIBOSPH_TARGET_CLONES void derivative_over_r_loop(const double* r2, double* out, std::size_t n) {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) out[k] = SuperGaussianKernel::derivative_over_r(r2[k], h);
}

/// n distances spread evenly over [0, κ h); squared if `squared`.
std::vector<double> distances(std::size_t n, bool squared) {
    std::vector<double> r(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double rk = kappa * h * (static_cast<double>(k) + 0.5) / static_cast<double>(n);
        r[k] = squared ? rk * rk : rk;
    }
    return r;
}

template <void (*Loop)(const double*, double*, std::size_t)>
void run_loop(benchmark::State& state, bool squared) {
    const std::vector<double> in = distances(n_values, squared);
    std::vector<double> out(n_values);
    for (auto _ : state) {
        Loop(in.data(), out.data(), n_values);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_values));
}

/// W(r, h) on an array of r.
void BM_KernelValue(benchmark::State& state) {
    run_loop<value_loop>(state, false);
}

/// (dW/dr)/r on an array of r², the factor of ∇_i W_ij in every pair term.
void BM_KernelDerivativeOverR(benchmark::State& state) {
    run_loop<derivative_over_r_loop>(state, true);
}

BENCHMARK(BM_KernelValue);
BENCHMARK(BM_KernelDerivativeOverR);

}  // namespace
}  // namespace tribosph::bench
