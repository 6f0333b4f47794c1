#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tribosph::testing_support {

/// Runs the scope on one OpenMP thread and restores the thread count afterwards: for systems
/// of a few hundred particles, whose many tiny parallel regions per step would make a run on a
/// machine with busy cores take 100× longer (measured: 35 s instead of 0.2 s for 600 steps).
struct SingleThread {
#ifdef _OPENMP
    int saved = omp_get_max_threads();
    SingleThread() {
        omp_set_num_threads(1);
    }
    ~SingleThread() {
        omp_set_num_threads(saved);
    }
#endif
};

}  // namespace tribosph::testing_support
