// sph::fast_exp_nonpositive against std::exp: relative error over [−700, 0], the clamp below
// −700, and the SIMD-lane version lane by lane equal to the scalar one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sph/fast_exp.hpp"
#include "sph/lanes_check.hpp"

namespace {

using tribosph::sph::fast_exp_nonpositive;

TEST(FastExp, WithinFourUnitsInTheSixteenthDigitOfStdExpDownToMinus700) {
    double worst = 0, worst_x = 0;
    constexpr int n = 2'000'000;
    for (int k = 0; k <= n; ++k) {
        const double x = -700.0 * k / n;
        const double exact = std::exp(x);
        const double rel = std::abs(fast_exp_nonpositive(x) - exact) / exact;
        if (rel > worst) worst = rel, worst_x = x;
    }
    // and densely where the pair loop evaluates it, −q² for q up to κ = 3
    for (int k = 0; k <= n; ++k) {
        const double x = -9.0 * k / n;
        const double rel = std::abs(fast_exp_nonpositive(x) - std::exp(x)) / std::exp(x);
        if (rel > worst) worst = rel, worst_x = x;
    }
    std::printf("[ exp ] worst relative error %.3e at x = %.6f\n", worst, worst_x);
    EXPECT_LT(worst, 4e-16);
    EXPECT_EQ(fast_exp_nonpositive(0.0), 1.0);
}

TEST(FastExp, ClampsBelowMinus700) {
    EXPECT_EQ(fast_exp_nonpositive(-800.0), fast_exp_nonpositive(-700.0));
    EXPECT_EQ(fast_exp_nonpositive(-1e300), fast_exp_nonpositive(-700.0));
    EXPECT_GT(fast_exp_nonpositive(-700.0), 0.0);
}

TEST(FastExp, LanesGiveTheScalarResultInEveryLane) {
    tribosph::sph::test::expect_lanes_give_the_scalar_result(
        [](auto x) { return fast_exp_nonpositive(x); },
        [](std::size_t k) { return -0.0137 * static_cast<double>(k); }, 1000);
}

}  // namespace
