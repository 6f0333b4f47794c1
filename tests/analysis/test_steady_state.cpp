// Steady-state statistics (analysis/steady_state): the t quantile against its table, MSER's
// truncation of a decaying transient, the integrated autocorrelation time of AR(1) processes,
// and the coverage of batch-means intervals (which treating correlated samples as independent
// does not reach).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/steady_state.hpp"

namespace tribosph::analysis {
namespace {

/// n samples of x_j = φ x_{j−1} + e_j, e_j ~ N(0, 1), started in its stationary distribution.
std::vector<double> ar1(std::size_t n, double phi, std::mt19937_64& rng) {
    std::normal_distribution<double> e(0.0, 1.0);
    std::vector<double> x(n);
    double v = e(rng) / std::sqrt(1.0 - phi * phi);
    for (auto& xi : x) xi = v = phi * v + e(rng);
    return x;
}

TEST(SteadyState, StudentTQuantileMatchesItsTable) {
    const std::pair<std::size_t, double> table[] = {
        {1, 12.706204736}, {2, 4.302652730},  {5, 2.570581836},
        {9, 2.262157163},  {10, 2.228138852}, {19, 2.093024054},
        {29, 2.045229642}, {99, 1.984216952}, {100000, 1.959983986}};
    for (const auto& [dof, t] : table) EXPECT_NEAR(student_t_975(dof), t, 2e-5 * t) << dof;
    EXPECT_TRUE(std::isnan(student_t_975(0)));
}

TEST(SteadyState, MserCutsADecayingTransient) {
    // y_j = 5 exp(−j/20) + N(0, 0.1²), 1000 samples: the excess falls to the noise's standard
    // error of the mean near j = 20 ln(5 / 0.003) = 150.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 0.1);
    std::vector<double> y(1000);
    for (std::size_t j = 0; j < y.size(); ++j)
        y[j] = 5.0 * std::exp(-double(j) / 20.0) + noise(rng);
    const std::size_t d = mser_truncation(y);
    EXPECT_GT(d, 60u);
    EXPECT_LT(d, 250u);
    EXPECT_EQ(mser_truncation(std::vector<double>{1.0, 2.0}), 0u);
    // A constant series needs no truncation.
    EXPECT_EQ(mser_truncation(std::vector<double>(100, 3.0)), 0u);
}

TEST(SteadyState, IntegratedAutocorrelationTimeOfAr1) {
    std::mt19937_64 rng(17);
    // τ = ½ + φ / (1 − φ): 0.5 for white noise, 4.5 for φ = 0.8.
    EXPECT_NEAR(integrated_autocorrelation_time(ar1(20000, 0.0, rng)), 0.5, 0.05);
    EXPECT_NEAR(integrated_autocorrelation_time(ar1(20000, 0.8, rng)), 4.5, 0.6);
    // Correlated over more than a twentieth of the record: undefined.
    EXPECT_TRUE(std::isnan(integrated_autocorrelation_time(ar1(200, 0.995, rng))));
    EXPECT_TRUE(std::isnan(integrated_autocorrelation_time(std::vector<double>(50, 1.0))));
}

TEST(SteadyState, BatchMeansIntervalsCoverTheMeanOfACorrelatedSignal) {
    // 400 records of 4000 samples of AR(1), φ = 0.8 (τ = 4.5): batches of 33 samples (1 +
    // 8 (τ − ½), the analysis' default rule) cover the true mean 0 in about 95 % of the records
    // (0.938 over 3000 records; 1 + 6 (τ − ½): 0.920, 2 τ: 0.87); batches of 1 sample
    // (independent samples assumed) in far fewer.
    std::mt19937_64 rng(23);
    int covered = 0, naive_covered = 0;
    constexpr int records = 400;
    for (int r = 0; r < records; ++r) {
        const std::vector<double> x = ar1(4000, 0.8, rng);
        const BatchMeans b = batch_means(x, 33, 10);
        ASSERT_EQ(b.batches, 121u);
        covered += std::abs(b.mean) <= b.ci95;
        const BatchMeans naive = batch_means(x, 1, 10);
        naive_covered += std::abs(naive.mean) <= naive.ci95;
    }
    const double coverage = double(covered) / records, naive = double(naive_covered) / records;
    std::printf("[ steady ] 95%% interval coverage: batch means %.3f, independent samples %.3f\n",
                coverage, naive);
    EXPECT_GT(coverage, 0.91);
    EXPECT_LT(coverage, 0.985);
    EXPECT_LT(naive, 0.75);
}

TEST(SteadyState, NoErrorBarBelowTheFewestBlocks) {
    const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const BatchMeans b = batch_means(x, 1, 10);
    EXPECT_EQ(b.batches, 9u);
    EXPECT_DOUBLE_EQ(b.mean, 5.0);
    EXPECT_TRUE(std::isnan(b.stderr_));
    EXPECT_TRUE(std::isnan(b.ci95));
    const BatchMeans two = batch_means(x, 4, 2);  // 2 batches (1..4, 5..8), 9 dropped
    EXPECT_EQ(two.batches, 2u);
    EXPECT_NEAR(two.stderr_, 2.0, 1e-12);  // means 2.5, 6.5: sd 2 sqrt(2), over sqrt(2)
    EXPECT_EQ(batch_means(x, 10, 1).batches, 0u);
    EXPECT_TRUE(std::isnan(batch_means(x, 10, 1).mean));
}

}  // namespace
}  // namespace tribosph::analysis
