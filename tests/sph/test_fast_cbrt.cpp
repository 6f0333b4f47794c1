// sph::fast_cbrt_positive against the cube root in long double: units in the last place over the
// normal doubles and densely around the particle volumes of the CG levels, exact cubes of powers of
// two, and the SIMD-lane version lane by lane equal to the scalar one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sph/fast_cbrt.hpp"
#include "sph/lanes_check.hpp"

namespace {

using tribosph::sph::fast_cbrt_positive;

/// |a − b| in units of the spacing of doubles at b.
double ulps(double a, double b) {
    return std::abs(a - b) / (std::nextafter(b, INFINITY) - b);
}

TEST(FastCbrt, WithinOneUnitInTheLastPlaceOfTheCubeRoot) {
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> decade(-307.0, 308.0);
    // m/ρ of a particle: (a_CG)³ from N_l = 100 to 1000 and beyond, a few per cent either way
    std::uniform_real_distribution<double> volume(1e-21, 1e-16);
    double worst = 0, worst_x = 0;
    for (int k = 0; k < 2'000'000; ++k) {
        const double x = k % 2 ? std::pow(10.0, decade(rng)) : volume(rng);
        const auto exact = static_cast<double>(std::cbrt(static_cast<long double>(x)));
        const double e = ulps(fast_cbrt_positive(x), exact);
        if (e > worst) worst = e, worst_x = x;
    }
    std::printf("[ cbrt ] worst %.1f ulp at x = %.6e\n", worst, worst_x);
    EXPECT_LE(worst, 1.0);
    EXPECT_GT(worst, 0.0);  // the check sees a difference: it is not the reference itself
}

TEST(FastCbrt, CubesOfPowersOfTwoAreExact) {
    for (int k = -340; k <= 340; ++k) {
        const double root = std::ldexp(1.0, k);
        EXPECT_EQ(fast_cbrt_positive(root * root * root), root) << "2^" << k;
    }
}

TEST(FastCbrt, LanesGiveTheScalarResultInEveryLane) {
    tribosph::sph::test::expect_lanes_give_the_scalar_result(
        [](auto x) { return fast_cbrt_positive(x); },
        [](std::size_t k) { return 1e-19 * (1.0 + 0.013 * static_cast<double>(k)); }, 1000);
}

}  // namespace
