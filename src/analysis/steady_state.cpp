#include "analysis/steady_state.hpp"

#include <cmath>
#include <iterator>
#include <limits>

#include "analysis/signal_stats.hpp"

namespace tribosph::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::size_t mser_truncation(std::span<const double> y) {
    const std::size_t n = y.size();
    if (n < 4) return 0;
    // Suffix sums of y and y² give each candidate's statistic in O(1).
    std::vector<double> sum(n + 1, 0.0), sum_sq(n + 1, 0.0);
    for (std::size_t j = n; j-- > 0;)
        sum[j] = sum[j + 1] + y[j], sum_sq[j] = sum_sq[j + 1] + y[j] * y[j];
    std::size_t best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (std::size_t d = 0; d <= n / 2; ++d) {
        const double m = static_cast<double>(n - d);
        const double mean_d = sum[d] / m;
        const double squares = std::max(0.0, sum_sq[d] - m * mean_d * mean_d);
        const double value = squares / (m * m);
        if (value < best_value) best_value = value, best = d;
    }
    return best;
}

double integrated_autocorrelation_time(std::span<const double> y) {
    const std::size_t n = y.size();
    if (n < 4 || is_constant(y)) return kNaN;
    const double m = mean(y);
    double c0 = 0.0;
    for (const double v : y) c0 += (v - m) * (v - m);
    double tau = 0.5;
    for (std::size_t k = 1; k <= n / 4; ++k) {
        double ck = 0.0;
        for (std::size_t i = 0; i + k < n; ++i) ck += (y[i] - m) * (y[i + k] - m);
        tau += ck / c0;
        if (static_cast<double>(k) >= 5.0 * tau) return std::max(tau, 0.5);
    }
    return kNaN;
}

double student_t_975(std::size_t dof) {
    // Exact to 10 digits for 1 … 8 degrees of freedom (tables of the t distribution).
    static constexpr double small[] = {kNaN,        12.706204736, 4.302652730,
                                       3.182446305, 2.776445105,  2.570581836,
                                       2.446911851, 2.364624252,  2.306004135};
    if (dof < std::size(small)) return small[dof];
    // Cornish–Fisher expansion of the t quantile about the normal one, z = 1.959963984540054.
    const double z = 1.959963984540054, v = static_cast<double>(dof);
    const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
    return z + (z3 + z) / (4.0 * v) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * v * v) +
           (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * v * v * v) +
           (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z) /
               (92160.0 * v * v * v * v);
}

BatchMeans batch_means(std::span<const double> y, std::size_t batch, std::size_t min_batches) {
    BatchMeans b;
    const std::vector<double> means = block_average(y, batch);
    b.batches = batch == 0 || y.size() < batch ? 0 : means.size();
    b.mean = b.batches > 0 ? mean(means) : kNaN;
    b.stderr_ = b.ci95 = kNaN;
    if (b.batches < std::max<std::size_t>(min_batches, 2)) return b;
    const double k = static_cast<double>(b.batches);
    const double sample_sd = standard_deviation(means) * std::sqrt(k / (k - 1.0));
    b.stderr_ = sample_sd / std::sqrt(k);
    b.ci95 = student_t_975(b.batches - 1) * b.stderr_;
    return b;
}

RatioOfBatchMeans ratio_of_batch_means(std::span<const double> y, std::span<const double> x,
                                       std::size_t batch, std::size_t min_batches) {
    RatioOfBatchMeans r;
    r.ratio = r.stderr_ = r.ci95 = kNaN;
    if (y.size() != x.size()) return r;
    const BatchMeans bx = batch_means(x, batch, min_batches);
    r.batches = bx.batches;
    if (r.batches == 0 || bx.mean == 0.0) return r;
    const std::vector<double> ys = block_average(y, batch), xs = block_average(x, batch);
    r.ratio = mean(ys) / bx.mean;
    if (!std::isfinite(bx.ci95) || std::abs(bx.mean) <= bx.ci95) return r;
    std::vector<double> residual(ys.size());
    for (std::size_t b = 0; b < ys.size(); ++b) residual[b] = ys[b] - r.ratio * xs[b];
    const double k = static_cast<double>(r.batches);
    const double sample_sd = standard_deviation(residual) * std::sqrt(k / (k - 1.0));
    r.stderr_ = sample_sd / (std::sqrt(k) * std::abs(bx.mean));
    r.ci95 = student_t_975(r.batches - 1) * r.stderr_;
    return r;
}

}  // namespace tribosph::analysis
