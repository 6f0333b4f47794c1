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

// The single-precision exp of run.precision = "mixed", both vector widths.
template <class V>
static double worst_float_exp_error(double lowest) {
    double worst = 0;
    constexpr int n = 400'000;
    for (int k = 0; k <= n; k += tribosph::sph::lane_count * 2) {
        V x;
        for (std::size_t l = 0; l < sizeof(V) / sizeof(float); ++l)
            x[l] = static_cast<float>(lowest * std::min(k + static_cast<int>(l), n) / n);
        const V e = tribosph::sph::fast_exp_unclamped(x);
        for (std::size_t l = 0; l < sizeof(V) / sizeof(float); ++l) {
            const double exact = std::exp(static_cast<double>(x[l]));
            worst = std::max(worst, std::abs(e[l] - exact) / exact);
        }
    }
    return worst;
}

TEST(FastExp, SinglePrecisionWithinThreeUnitsInTheSeventhDigitDownToMinus80) {
    using tribosph::sph::FloatLanes;
    using tribosph::sph::WideFloatLanes;
    for (const double lowest : {-9.0, -80.0}) {
        const double narrow = worst_float_exp_error<FloatLanes>(lowest);
        const double wide = worst_float_exp_error<WideFloatLanes>(lowest);
        std::printf("[ exp ] float over [%g, 0]: worst relative error %.3e (8 lanes), %.3e (16)\n",
                    lowest, narrow, wide);
        EXPECT_LT(narrow, 3e-7);
        EXPECT_LT(wide, 3e-7);
    }
    // below −80 the argument is clamped (finite, positive)
    const FloatLanes e = tribosph::sph::fast_exp_unclamped(FloatLanes{} - 1e30f);
    EXPECT_GT(e[0], 0.0f);
    EXPECT_TRUE(std::isfinite(e[0]));
}
