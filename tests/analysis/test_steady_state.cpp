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

TEST(SteadyState, RatioOfBatchMeansOfProportionalSignalsIsExact) {
    // y = 0.3 x: every residual y_b − R x_b is zero, so the interval has no width; the batches
    // are those of batch_means (an incomplete last one dropped).
    std::vector<double> x(95), y(95);
    for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = 2.0 + std::sin(0.37 * double(i));
        y[i] = 0.3 * x[i];
    }
    const RatioOfBatchMeans r = ratio_of_batch_means(y, x, 9, 10);
    EXPECT_EQ(r.batches, 10u);
    EXPECT_NEAR(r.ratio, 0.3, 1e-15);
    EXPECT_NEAR(r.ci95, 0.0, 1e-15);
    // y = 0.3 x + d_b with d_b = ±e alternating per batch, x̄ = 2 (x constant here): the residuals'
    // sample standard deviation is e sqrt(10/9), so ci95 = t_{0.975, 9} e sqrt(10/9) / (sqrt(10)
    // 2).
    const double e = 0.01;
    std::vector<double> xc(90, 2.0), yc(90);
    for (std::size_t i = 0; i < yc.size(); ++i) yc[i] = 0.6 + ((i / 9) % 2 ? -e : e);
    const RatioOfBatchMeans c = ratio_of_batch_means(yc, xc, 9, 10);
    EXPECT_NEAR(c.ratio, 0.3, 1e-15);
    EXPECT_NEAR(c.ci95, 2.262157163 * e * std::sqrt(10.0 / 9.0) / (std::sqrt(10.0) * 2.0), 1e-7);
    // Fewer batches than asked for: a ratio, no interval.
    const RatioOfBatchMeans few = ratio_of_batch_means(yc, xc, 10, 10);
    EXPECT_EQ(few.batches, 9u);
    EXPECT_NEAR(few.ratio, 0.3, 1e-3);
    EXPECT_TRUE(std::isnan(few.ci95));
    // Mismatched lengths or a zero denominator: NaN, no error.
    EXPECT_TRUE(std::isnan(ratio_of_batch_means(yc, x, 9, 10).ratio));
    EXPECT_TRUE(std::isnan(ratio_of_batch_means(yc, std::vector<double>(90, 0.0), 9, 10).ratio));
}

TEST(SteadyState, RatioOfBatchMeansHasNoIntervalWhereTheDenominatorMayBeZero) {
    // x's batch means scatter about 0.05 with a standard error far above it: the ratio is
    // unbounded within the interval of x̄ (Fieller), so no linearised interval is given.
    std::mt19937_64 rng(31);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> x(400), y(400);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.05 + noise(rng), y[i] = 1.0 + noise(rng);
    const RatioOfBatchMeans r = ratio_of_batch_means(y, x, 20, 10);
    EXPECT_EQ(r.batches, 20u);
    EXPECT_TRUE(std::isfinite(r.ratio));
    EXPECT_TRUE(std::isnan(r.ci95));
    // The same numerator over a denominator well resolved from zero: an interval.
    for (auto& xi : x) xi += 10.0;
    EXPECT_TRUE(std::isfinite(ratio_of_batch_means(y, x, 20, 10).ci95));
}

TEST(SteadyState, RatioOfBatchMeansCoversTheRatioOfCorrelatedMeans) {
    // y = 0.4 x + AR(1) and x = 5 + AR(1) (φ = 0.8, τ = 4.5, the two processes correlated):
    // the true ratio E[y]/E[x] = 0.4. Batches of 33 (the analysis' rule for τ = 4.5) cover it
    // in about 95 % of 400 records.
    std::mt19937_64 rng(41);
    int covered = 0;
    constexpr int records = 400;
    for (int r = 0; r < records; ++r) {
        const std::vector<double> a = ar1(4000, 0.8, rng), b = ar1(4000, 0.8, rng);
        std::vector<double> x(a.size()), y(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            x[i] = 5.0 + a[i];
            y[i] = 0.4 * x[i] + 0.5 * (a[i] + b[i]);
        }
        const RatioOfBatchMeans q = ratio_of_batch_means(y, x, 33, 10);
        ASSERT_EQ(q.batches, 121u);
        covered += std::abs(q.ratio - 0.4) <= q.ci95;
    }
    const double coverage = double(covered) / records;
    std::printf("[ steady ] ratio estimator: 95%% interval coverage %.3f\n", coverage);
    EXPECT_GT(coverage, 0.91);
    EXPECT_LT(coverage, 0.985);
}

}  // namespace
}  // namespace tribosph::analysis
