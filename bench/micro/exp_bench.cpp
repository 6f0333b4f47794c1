// sph::fast_exp_nonpositive, sph::fast_exp_unclamped (the pair loop's) and std::exp, each in a SIMD
// loop over an L1-resident array of arguments in [−κ², 0] (the range of −q² inside the cutoff).
// Reports the time per exp.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sph/fast_exp.hpp"
#include "sph/simd_dispatch.hpp"

namespace tribosph::bench {
namespace {

constexpr std::size_t n_values = 2048;  // 2 × 16 KiB: input and output stay in L1
constexpr double kappa2 = 9.0;          // sph.cutoff_h²

TRIBOSPH_TARGET_CLONES void fast_exp_loop(const double* x, double* out, std::size_t n) {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) out[k] = sph::fast_exp_nonpositive(x[k]);
}

/// In the pair loop's vectors (sph::Lanes), as the pair loop calls it: its table of 2^(j/16)
/// is one permute there, where a loop of scalar calls would gather.
TRIBOSPH_TARGET_CLONES void fast_exp_unclamped_loop(const double* x, double* out, std::size_t n) {
    for (std::size_t k = 0; k + sph::lane_count <= n; k += sph::lane_count) {
        sph::Lanes v;
        std::memcpy(&v, x + k, sizeof v);
        v = sph::fast_exp_unclamped(v);
        std::memcpy(out + k, &v, sizeof v);
    }
}

TRIBOSPH_TARGET_CLONES void std_exp_loop(const double* x, double* out, std::size_t n) {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) out[k] = std::exp(x[k]);
}

template <void (*Loop)(const double*, double*, std::size_t)>
void run_loop(benchmark::State& state) {
    std::vector<double> x(n_values), out(n_values);
    for (std::size_t k = 0; k < n_values; ++k)
        x[k] = -kappa2 * (static_cast<double>(k) + 0.5) / static_cast<double>(n_values);
    for (auto _ : state) {
        Loop(x.data(), out.data(), n_values);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    const auto exps = static_cast<double>(n_values);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_values));
    state.counters["time_per_exp"] = benchmark::Counter(
        exps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FastExpNonpositive(benchmark::State& state) {
    run_loop<fast_exp_loop>(state);
}
void BM_FastExpUnclamped(benchmark::State& state) {
    run_loop<fast_exp_unclamped_loop>(state);
}
void BM_StdExp(benchmark::State& state) {
    run_loop<std_exp_loop>(state);
}

BENCHMARK(BM_FastExpNonpositive);
BENCHMARK(BM_FastExpUnclamped);
BENCHMARK(BM_StdExp);

}  // namespace
}  // namespace tribosph::bench
