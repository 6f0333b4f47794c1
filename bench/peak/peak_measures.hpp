#pragma once

#include <cstddef>

namespace tribosph::bench {

/// The vector width these measurements were compiled for (-march=native), in doubles.
int simd_doubles();

/// Peak FP64 FMA rate in GFLOP/s (an FMA counts as 2 flops): every thread runs independent
/// FMA chains held in vector registers (enough of them to cover the FMA latency). Best of 5.
double fma_gflops(int threads);
/// The same in FP32 (twice the lanes per register).
double fma32_gflops(int threads);

/// STREAM triad a = b + s c over three arrays of `doubles_per_array` doubles, in GB/s, counted
/// as STREAM does (24 bytes per element: two loads and one store). Best of 10.
double triad_gbs(int threads, std::size_t doubles_per_array);

/// Wall time per sph::fast_exp_nonpositive in a SIMD loop, in ns, as throughput over all the
/// threads (wall time / exps of all threads). Each thread sweeps its own L2-resident array of
/// arguments in [−9, 0] repeatedly, so that the exp and not the memory is timed. Best of 5.
double exp_ns(int threads);
/// The same for the single-precision exp of run.precision = "mixed" (16 floats per vector).
double exp32_ns(int threads);

}  // namespace tribosph::bench
