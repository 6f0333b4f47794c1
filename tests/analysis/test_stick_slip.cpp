#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/signal_stats.hpp"
#include "analysis/stick_slip.hpp"

namespace tribosph::analysis {
namespace {

/// Stick-slip saw tooth of period 1 in `phase`: a slow rise from 1 to 3 over 90 % of the period,
/// then a sudden drop over the last 10 %; its maxima are at phase 0.9 (mod 1).
double saw_tooth(double phase) {
    const double p = phase - std::floor(phase);
    return p < 0.9 ? 1.0 + 2.0 * p / 0.9 : 3.0 - 2.0 * (p - 0.9) / 0.1;
}

struct Signal {
    std::vector<double> position, value;
};

/// n samples at spacing dx of f(position / period).
template <class F>
Signal sample(std::size_t n, double dx, double period, F f) {
    Signal s;
    for (std::size_t i = 0; i < n; ++i) {
        s.position.push_back(static_cast<double>(i) * dx);
        s.value.push_back(f(s.position.back() / period));
    }
    return s;
}

/// Prominence threshold as friction_analysis uses it: 25 % of the peak-to-peak range.
double threshold(const std::vector<double>& x) {
    const ValueRange r = value_range(x);
    return 0.25 * (r.max - r.min);
}

TEST(StickSlip, SawToothPeriodIsExactWhenCommensurate) {
    // 100 samples per period, phase built from the integer index so every tooth is identical.
    Signal s;
    for (std::size_t i = 0; i < 1000; ++i) {
        s.position.push_back(static_cast<double>(i) * 0.01);
        s.value.push_back(saw_tooth(static_cast<double>(i % 100) / 100.0));
    }
    const PeakPeriod p = peak_period(s.position, s.value, threshold(s.value));
    EXPECT_EQ(p.n_peaks, 10u);
    EXPECT_NEAR(p.period, 1.0, 1e-9);
    EXPECT_NEAR(p.spread, 0.0, 1e-9);
    EXPECT_NEAR(autocorrelation_period(s.value, 0.01), 1.0, 1e-3);
}

TEST(StickSlip, SawToothPeriodNotAMultipleOfTheSpacing) {
    const double period = 0.3737, dx = 0.01;
    const Signal s = sample(2000, dx, period, saw_tooth);
    const PeakPeriod p = peak_period(s.position, s.value, threshold(s.value));
    EXPECT_EQ(p.n_peaks, 53u);  // maxima at (0.9 + k)·0.3737 <= 19.99, k = 0 … 52
    EXPECT_NEAR(p.period, period, 0.5 * dx);
    EXPECT_LT(p.spread, dx);
    EXPECT_NEAR(autocorrelation_period(s.value, dx), period, 0.2 * dx);
}

TEST(StickSlip, NoisySawTooth) {
    std::mt19937 rng(12345);
    std::normal_distribution<double> noise(0.0, 0.1);  // 5 % of the 2.0 peak-to-peak range
    const double period = 1.0, dx = 0.01;
    const Signal s =
        sample(1000, dx, period, [&](double phase) { return saw_tooth(phase) + noise(rng); });
    const PeakPeriod p = peak_period(s.position, s.value, threshold(s.value));
    EXPECT_EQ(p.n_peaks, 10u);
    EXPECT_NEAR(p.period, period, 3.0 * dx);
    EXPECT_LT(p.spread, 5.0 * dx);
    EXPECT_NEAR(autocorrelation_period(s.value, dx), period, 2.0 * dx);
}

TEST(StickSlip, MedianSpacingIgnoresAMissedPeak) {
    // Ten teeth with the fifth one flattened: spacings are 1 (×7) and 2 (×1).
    Signal s;
    for (std::size_t i = 0; i < 1000; ++i) {
        s.position.push_back(static_cast<double>(i) * 0.01);
        s.value.push_back(i / 100 == 4 ? 1.0 : saw_tooth(static_cast<double>(i % 100) / 100.0));
    }
    const PeakPeriod p = peak_period(s.position, s.value, threshold(s.value));
    EXPECT_EQ(p.n_peaks, 9u);
    EXPECT_NEAR(p.period, 1.0, 1e-9);
    EXPECT_NEAR(p.spread, std::sqrt(7.0) / 8.0, 1e-9);  // population std. dev. of the spacings
}

TEST(StickSlip, PureSine) {
    const double period = 0.3737, dx = 0.01;
    const Signal s = sample(1500, dx, period,
                            [](double phase) { return std::sin(2.0 * std::numbers::pi * phase); });
    const PeakPeriod p = peak_period(s.position, s.value, threshold(s.value));
    EXPECT_EQ(p.n_peaks, 40u);  // maxima at (0.25 + k)·0.3737 <= 14.99, k = 0 … 39
    EXPECT_NEAR(p.period, period, 0.05 * dx);
    EXPECT_LT(p.spread, 0.1 * dx);
    EXPECT_NEAR(autocorrelation_period(s.value, dx), period, 0.05 * dx);
}

TEST(StickSlip, ConstantSignalHasNoPeriod) {
    const std::vector<double> position{0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
    const std::vector<double> value(position.size(), 0.3);
    const PeakPeriod p = peak_period(position, value, 0.0);
    EXPECT_EQ(p.n_peaks, 0u);
    EXPECT_TRUE(std::isnan(p.period));
    EXPECT_TRUE(std::isnan(p.spread));
    EXPECT_TRUE(std::isnan(autocorrelation_period(value, 1.0)));
}

TEST(StickSlip, OnePeakIsNotAPeriod) {
    const std::vector<double> position{0.0, 1.0, 2.0, 3.0, 4.0};
    const std::vector<double> value{0.0, 1.0, 3.0, 1.0, 0.0};
    const PeakPeriod p = peak_period(position, value, 0.0);
    EXPECT_EQ(p.n_peaks, 1u);
    EXPECT_TRUE(std::isnan(p.period));
    EXPECT_TRUE(std::isnan(p.spread));
}

TEST(StickSlip, MismatchedOrDegenerateInputGivesNaN) {
    const Signal s = sample(500, 0.01, 1.0, saw_tooth);
    const std::vector<double> short_position(s.position.begin(), s.position.begin() + 10);
    EXPECT_TRUE(std::isnan(peak_period(short_position, s.value, 0.0).period));
    EXPECT_TRUE(std::isnan(autocorrelation_period(s.value, 0.0)));
    EXPECT_TRUE(std::isnan(autocorrelation_period(std::vector<double>{1.0, 2.0, 1.0}, 1.0)));
}

TEST(StickSlip, WhiteNoiseHasNoAutocorrelationPeriod) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> x(4000);
    for (double& v : x) v = noise(rng);
    EXPECT_TRUE(std::isnan(autocorrelation_period(x, 1.0)));
}

TEST(StickSlip, AutocorrelationOverBudgetIsSubsampled) {
    // 10 000 samples would need 5e7 operations; a 1e4 budget forces block averaging by 71.
    const double dx = 0.001;
    const Signal s = sample(10000, dx, 1.0, saw_tooth);
    const double full = autocorrelation_period(s.value, dx);
    const double coarse = autocorrelation_period(s.value, dx, 1e4);
    EXPECT_NEAR(full, 1.0, 0.1 * dx);
    EXPECT_NEAR(coarse, 1.0, 71.0 * dx);
    EXPECT_GT(std::abs(coarse - full), 1e-4);  // the coarse estimate was computed differently
    // A budget too small for even 4 blocks leaves nothing to correlate.
    EXPECT_TRUE(std::isnan(autocorrelation_period(s.value, dx, 1.0)));
}

}  // namespace
}  // namespace tribosph::analysis
