#include "analysis/signal_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tribosph::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Relative peak-to-peak range below which a signal counts as constant (rounding noise).
constexpr double kConstantTolerance = 1e-12;

/// For every sample i, the minimum of x over (p_i, i], where p_i is the nearest earlier sample
/// strictly higher than x_i (or −1). Each stack entry holds its segment minimum, the minimum
/// over (index below it on the stack, its own index], so popped segments merge in O(1).
std::vector<double> left_bases(std::span<const double> x) {
    struct Entry {
        std::size_t index;
        double segment_min;
    };
    std::vector<Entry> stack;
    std::vector<double> base(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        double m = x[i];
        while (!stack.empty() && x[stack.back().index] <= x[i]) {
            m = std::min(m, stack.back().segment_min);
            stack.pop_back();
        }
        base[i] = m;
        stack.push_back({i, m});
    }
    return base;
}

}  // namespace

double mean(std::span<const double> x) {
    if (x.empty()) return kNaN;
    return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double median(std::span<const double> x) {
    if (x.empty()) return kNaN;
    std::vector<double> v(x.begin(), x.end());
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    if (v.size() % 2 == 1) return v[mid];
    const double upper = v[mid];
    const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

double standard_deviation(std::span<const double> x) {
    if (x.empty()) return kNaN;
    const double m = mean(x);
    double sum_sq = 0.0;
    for (const double v : x) sum_sq += (v - m) * (v - m);
    return std::sqrt(sum_sq / static_cast<double>(x.size()));
}

ValueRange value_range(std::span<const double> x) {
    if (x.empty()) return {kNaN, kNaN};
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return {*lo, *hi};
}

bool is_constant(std::span<const double> x) {
    if (x.empty()) return true;
    const ValueRange r = value_range(x);
    const double scale = std::max(std::abs(r.min), std::abs(r.max));
    return r.max - r.min <= kConstantTolerance * scale;
}

std::vector<double> block_average(std::span<const double> x, std::size_t stride) {
    stride = std::max<std::size_t>(stride, 1);
    std::vector<double> y(x.size() / stride);
    for (std::size_t j = 0; j < y.size(); ++j) y[j] = mean(x.subspan(j * stride, stride));
    return y;
}

double parabola_vertex(double left, double centre, double right) {
    const double curvature = left - 2.0 * centre + right;
    if (!(curvature < 0.0)) return 0.0;
    return std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
}

std::vector<Peak> find_peaks(std::span<const double> x, double min_prominence) {
    std::vector<Peak> peaks;
    if (x.size() < 3) return peaks;
    const std::vector<double> left = left_bases(x);
    std::vector<double> reversed(x.rbegin(), x.rend());
    const std::vector<double> right_reversed = left_bases(reversed);
    const std::size_t n = x.size();

    std::size_t i = 1;
    while (i + 1 < n) {
        if (!(x[i - 1] < x[i])) {
            ++i;
            continue;
        }
        std::size_t last = i;  // end of a possible flat top
        while (last + 1 < n && x[last + 1] == x[i]) ++last;
        if (last + 1 < n && x[last + 1] < x[i]) {
            const std::size_t top = i + (last - i) / 2;
            const double base = std::max(left[i], right_reversed[n - 1 - last]);
            const double prominence = x[i] - base;
            if (prominence >= min_prominence) {
                const double offset = last == i ? parabola_vertex(x[i - 1], x[i], x[i + 1]) : 0.0;
                peaks.push_back({top, offset, prominence});
            }
        }
        i = last + 1;
    }
    return peaks;
}

Autocorrelation::Autocorrelation(std::span<const double> x) {
    if (x.size() < 2 || is_constant(x)) return;
    const double m = mean(x);
    centred_.reserve(x.size());
    sum_.assign(1, 0.0);
    sum_sq_.assign(1, 0.0);
    for (const double v : x) {
        centred_.push_back(v - m);
        sum_.push_back(sum_.back() + centred_.back());
        sum_sq_.push_back(sum_sq_.back() + centred_.back() * centred_.back());
    }
}

double Autocorrelation::operator()(std::size_t lag) const {
    const std::size_t n = centred_.size();
    if (!defined() || lag + 2 > n) return kNaN;
    const std::size_t m = n - lag;
    const double md = static_cast<double>(m);
    double sum_ab = 0.0;
    for (std::size_t i = 0; i < m; ++i) sum_ab += centred_[i] * centred_[i + lag];
    const double sum_a = sum_[m], sum_b = sum_[n] - sum_[lag];
    const double var_a = sum_sq_[m] - sum_a * sum_a / md;
    const double var_b = sum_sq_[n] - sum_sq_[lag] - sum_b * sum_b / md;
    if (!(var_a > 0.0 && var_b > 0.0)) return kNaN;
    return (sum_ab - sum_a * sum_b / md) / std::sqrt(var_a * var_b);
}

}  // namespace tribosph::analysis
