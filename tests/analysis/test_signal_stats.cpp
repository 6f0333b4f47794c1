#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/signal_stats.hpp"

namespace tribosph::analysis {
namespace {

TEST(SignalStats, MeanMedianDeviationOfKnownValues) {
    const std::vector<double> x{4.0, 1.0, 3.0, 2.0};
    EXPECT_DOUBLE_EQ(mean(x), 2.5);
    EXPECT_DOUBLE_EQ(median(x), 2.5);
    EXPECT_DOUBLE_EQ(median(std::vector<double>{5.0, -1.0, 3.0}), 3.0);
    EXPECT_DOUBLE_EQ(standard_deviation(x), std::sqrt(1.25));
    const ValueRange r = value_range(x);
    EXPECT_DOUBLE_EQ(r.min, 1.0);
    EXPECT_DOUBLE_EQ(r.max, 4.0);
}

TEST(SignalStats, EmptyInputGivesNaN) {
    const std::vector<double> empty;
    EXPECT_TRUE(std::isnan(mean(empty)));
    EXPECT_TRUE(std::isnan(median(empty)));
    EXPECT_TRUE(std::isnan(standard_deviation(empty)));
    EXPECT_TRUE(std::isnan(value_range(empty).min));
    EXPECT_TRUE(is_constant(empty));
    EXPECT_TRUE(find_peaks(empty, 0.0).empty());
    EXPECT_FALSE(Autocorrelation(empty).defined());
}

TEST(SignalStats, ConstantUpToRoundingIsConstant) {
    std::vector<double> x(100, 0.3);
    for (std::size_t i = 0; i < x.size(); i += 2) x[i] += 1e-17;
    EXPECT_TRUE(is_constant(x));
    EXPECT_TRUE(is_constant(std::vector<double>(5, 0.0)));
    x[3] = 0.31;
    EXPECT_FALSE(is_constant(x));
}

TEST(SignalStats, BlockAverageDropsIncompleteBlock) {
    const std::vector<double> x{1.0, 3.0, 5.0, 7.0, 100.0};
    const std::vector<double> y = block_average(x, 2);
    ASSERT_EQ(y.size(), 2u);
    EXPECT_DOUBLE_EQ(y[0], 2.0);
    EXPECT_DOUBLE_EQ(y[1], 6.0);
    EXPECT_EQ(block_average(x, 0).size(), x.size());
}

TEST(SignalStats, ParabolaVertexOfSampledParabola) {
    // y = −(t − 0.3)², sampled at −1, 0, 1.
    const auto y = [](double t) { return -(t - 0.3) * (t - 0.3); };
    EXPECT_NEAR(parabola_vertex(y(-1.0), y(0.0), y(1.0)), 0.3, 1e-12);
    EXPECT_DOUBLE_EQ(parabola_vertex(1.0, 1.0, 1.0), 0.0);   // flat: no vertex
    EXPECT_DOUBLE_EQ(parabola_vertex(0.0, -1.0, 0.0), 0.0);  // a minimum
}

TEST(SignalStats, PeakProminencesComputedByHand) {
    // Peaks at 1 (2.0), 3 (3.0), 5 (1.5), 7 (4.0); bases worked out on paper.
    const std::vector<double> x{0.0, 2.0, 1.0, 3.0, 0.0, 1.5, 1.0, 4.0, 0.0};
    const std::vector<Peak> peaks = find_peaks(x, 0.0);
    ASSERT_EQ(peaks.size(), 4u);
    const std::size_t index[] = {1, 3, 5, 7};
    const double prominence[] = {1.0, 3.0, 0.5, 4.0};
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(peaks[k].index, index[k]);
        EXPECT_DOUBLE_EQ(peaks[k].prominence, prominence[k]);
    }
    const std::vector<Peak> tall = find_peaks(x, 1.0);
    ASSERT_EQ(tall.size(), 3u);
    EXPECT_EQ(tall[0].index, 1u);
    EXPECT_EQ(tall[1].index, 3u);
    EXPECT_EQ(tall[2].index, 7u);
}

TEST(SignalStats, FlatTopAndEdgesAndEqualNeighbours) {
    const std::vector<Peak> flat = find_peaks(std::vector<double>{0.0, 1.0, 1.0, 1.0, 0.5}, 0.0);
    ASSERT_EQ(flat.size(), 1u);
    EXPECT_EQ(flat[0].index, 2u);
    EXPECT_DOUBLE_EQ(flat[0].offset, 0.0);
    EXPECT_DOUBLE_EQ(flat[0].prominence, 0.5);
    // Monotonic and edge maxima are not peaks; a shoulder (rise then flat to the end) is not.
    EXPECT_TRUE(find_peaks(std::vector<double>{3.0, 2.0, 1.0}, 0.0).empty());
    EXPECT_TRUE(find_peaks(std::vector<double>{0.0, 1.0, 1.0}, 0.0).empty());
    // Two equal peaks: each reaches past the other to the ends, both bases are 0.
    const std::vector<Peak> twins = find_peaks(std::vector<double>{0.0, 2.0, 1.0, 2.0, 0.0}, 0.0);
    ASSERT_EQ(twins.size(), 2u);
    EXPECT_DOUBLE_EQ(twins[0].prominence, 2.0);
    EXPECT_DOUBLE_EQ(twins[1].prominence, 2.0);
}

TEST(SignalStats, AutocorrelationOfSine) {
    const std::size_t n = 960, period = 48;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = 3.0 + std::sin(2.0 * std::numbers::pi * static_cast<double>(i) / period);
    }
    const Autocorrelation r(x);
    ASSERT_TRUE(r.defined());
    EXPECT_EQ(r.size(), n);
    EXPECT_DOUBLE_EQ(r(0), 1.0);
    EXPECT_NEAR(r(period), 1.0, 1e-2);
    EXPECT_NEAR(r(period / 2), -1.0, 1e-2);
    EXPECT_NEAR(r(period / 4), 0.0, 1e-2);
    EXPECT_TRUE(std::isnan(r(n - 1)));  // a single-sample overlap has no correlation
}

TEST(SignalStats, AutocorrelationIsOneAtThePeriodOfAPartialRecord) {
    // 7.3 periods of an asymmetric tooth: r(period) is 1 exactly, and below 1 either side.
    const std::size_t period = 40;
    std::vector<double> x(292);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double p = static_cast<double>(i % period) / period;
        x[i] = p * p * p;
    }
    const Autocorrelation r(x);
    EXPECT_NEAR(r(period), 1.0, 1e-12);
    EXPECT_LT(r(period - 1), 1.0 - 1e-3);
    EXPECT_LT(r(period + 1), 1.0 - 1e-3);
    EXPECT_NEAR(r(2 * period), 1.0, 1e-12);
}

TEST(SignalStats, AutocorrelationOfConstantIsUndefined) {
    const Autocorrelation r(std::vector<double>(200, 7.0));
    EXPECT_FALSE(r.defined());
    EXPECT_TRUE(std::isnan(r(1)));
}

}  // namespace
}  // namespace tribosph::analysis
