// tribosph_peak: this machine's FP64 (and FP32) FMA peak, STREAM-triad bandwidth and time per
// vectorised exp (sph::fast_exp_unclamped, the pair loop's, in double and in single precision),
// with 1 thread and with all threads
// (OMP_NUM_THREADS or all cores). Prints a Markdown table and one machine-readable line for
// bench/run.sh.
#include <omp.h>

#include <cstddef>
#include <cstdio>

#include "peak_measures.hpp"

namespace {

constexpr std::size_t triad_doubles = std::size_t{1} << 25;  // 256 MiB per array

}  // namespace

int main() {
    using namespace tribosph::bench;
    const int all = omp_get_max_threads();
    const double fma_1 = fma_gflops(1), fma_all = fma_gflops(all);
    const double bw_1 = triad_gbs(1, triad_doubles), bw_all = triad_gbs(all, triad_doubles);
    const double exp_1 = exp_ns(1), exp_all = exp_ns(all);
    const double fma32_1 = fma32_gflops(1), fma32_all = fma32_gflops(all);
    const double exp32_1 = exp32_ns(1), exp32_all = exp32_ns(all);

    std::printf("vector width: %d doubles (-march=native); all threads = %d\n\n", simd_doubles(),
                all);
    std::printf("| measure | 1 thread | %d threads |\n|---|---:|---:|\n", all);
    std::printf("| FP64 FMA peak [GFLOP/s, FMA = 2 flops] | %.1f | %.1f |\n", fma_1, fma_all);
    std::printf("| triad bandwidth, 3 x 256 MiB [GB/s] | %.1f | %.1f |\n", bw_1, bw_all);
    std::printf("| fast_exp_unclamped, each thread [ns per exp] | %.3f | %.3f |\n", exp_1,
                exp_all * all);
    std::printf(
        "| fast_exp_unclamped, throughput [ns = wall / exps of all threads] "
        "| %.3f | %.3f |\n",
        exp_1, exp_all);
    std::printf("| FP32 FMA peak [GFLOP/s] | %.1f | %.1f |\n", fma32_1, fma32_all);
    std::printf("| single-precision exp (16 floats a vector), throughput [ns] | %.3f | %.3f |\n\n",
                exp32_1, exp32_all);
    std::printf(
        "peak_fma_gflops_all=%.6g bandwidth_gbs_all=%.6g t_exp_ns_all=%.6g "
        "peak_fma_gflops_1=%.6g bandwidth_gbs_1=%.6g t_exp_ns_1=%.6g threads=%d "
        "peak_fma32_gflops_all=%.6g t_exp32_ns_all=%.6g\n",
        fma_all, bw_all, exp_all, fma_1, bw_1, exp_1, all, fma32_all, exp32_all);
    return 0;
}
