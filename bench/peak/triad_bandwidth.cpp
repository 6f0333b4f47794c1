#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>

#include "peak_measures.hpp"

namespace tribosph::bench {

double triad_gbs(int threads, std::size_t n) {
    const auto a = std::make_unique_for_overwrite<double[]>(n);
    const auto b = std::make_unique_for_overwrite<double[]>(n);
    const auto c = std::make_unique_for_overwrite<double[]>(n);
    const auto count = static_cast<std::ptrdiff_t>(n);
    // First touch by the same threads and schedule as the timed loop (NUMA placement).
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        a[i] = 0.0;
        b[i] = 1.0;
        c[i] = 2.0;
    }
    const double s = 3.0;
    double best = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < 10; ++rep) {
        const double t0 = omp_get_wtime();
#pragma omp parallel for num_threads(threads) schedule(static)
        for (std::ptrdiff_t i = 0; i < count; ++i) a[i] = b[i] + s * c[i];
        best = std::min(best, omp_get_wtime() - t0);
    }
    volatile double sink = a[count / 2];
    (void)sink;
    return 3.0 * sizeof(double) * static_cast<double>(n) / best / 1e9;
}

}  // namespace tribosph::bench
