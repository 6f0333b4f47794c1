// Growth factor per step of the time integrators (SPEC §5) on the solid's own waves
// (integrate::measure_growth: a small elastic system, nothing else acting, so that any growth of
// a small perturbation is the scheme's; bench/stability/growth_map.cpp prints the whole map).
//
// Analysis (shared/notes/integrator-stability.md): for one wave mode d/dt (v, S) = iω (S, v) the
// kick–drift–kick leapfrog with a predicted full step advances (y, p) by [[1 + z/2, z/2 + z²/2],
// [1, z]], z = iθ, θ = ω dt: its largest eigenvalue has modulus ≈ 1 + θ⁴/4 > 1 at every θ — the
// rates are evaluated at a prediction that extrapolates v and S with the rates of the step
// before, so the second kick feeds the mode's own phase error back into it. The staggered
// scheme (v kicked with the accelerations of S^n, then S from the half-step velocity) is
// Störmer–Verlet for this pair: |μ| = 1 exactly for θ ≤ 2, unstable beyond.
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstdio>
#include <string>

#include "integrate/growth_probe.hpp"

namespace integrate = tribosph::integrate;

namespace {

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

double growth_per_step(const std::string& integrator, double courant, long steps) {
    return integrate::measure_growth(integrate::free_block_config(integrator, courant), steps)
        .per_step;
}

}  // namespace

TEST(GrowthFactor, KickDriftKickGrowsAtEveryCourantNumberAsThetaToTheFourth) {
    const SingleThread one_thread;
    // The growth ∝ θ⁴: from C = 0.2 to 0.4 the excess g − 1 rises ~16× (measured ratios are
    // printed); at C = 0.4 a perturbation grows by e in a few hundred steps.
    const double g2 = growth_per_step("kdk", 0.2, 1600);
    const double g3 = growth_per_step("kdk", 0.3, 800);
    const double g4 = growth_per_step("kdk", 0.4, 400);
    std::printf(
        "[ growth ] kdk: g - 1 = %.3e (C = 0.2), %.3e (0.3), %.3e (0.4); "
        "ratios 0.3/0.2 %.2f (theta^4: 5.06), 0.4/0.2 %.2f (16)\n",
        g2 - 1, g3 - 1, g4 - 1, (g3 - 1) / (g2 - 1), (g4 - 1) / (g2 - 1));
    EXPECT_GT(g2, 1.0);
    EXPECT_GT(g3, g2);
    EXPECT_GT(g4, g3);
    EXPECT_GT((g4 - 1) / (g2 - 1), 8.0);  // fourth power: 16; second power would be 4
    EXPECT_LT((g4 - 1) / (g2 - 1), 32.0);
}

TEST(GrowthFactor, StaggeredIsNeutralUpToItsLimitAndUnstableBeyond) {
    const SingleThread one_thread;
    for (const double courant : {0.2, 0.5, 0.8}) {
        const double g = growth_per_step("staggered", courant, 800);
        std::printf("[ growth ] staggered: g - 1 = %.3e (C = %.2f)\n", g - 1, courant);
        EXPECT_LT(std::abs(g - 1), 2e-5) << "C = " << courant;
    }
    const double beyond = growth_per_step("staggered", 1.6, 400);
    std::printf("[ growth ] staggered: g - 1 = %.3e (C = 1.6)\n", beyond - 1);
    EXPECT_GT(beyond, 1.01);
}
