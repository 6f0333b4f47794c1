#pragma once

// Elementary statistics of uniformly sampled signals, used by the stick-slip and friction
// analysis of SPEC §6. Every function accepts empty input and answers NaN (or an empty result)
// instead of failing.

#include <cstddef>
#include <span>
#include <vector>

namespace tribosph::analysis {

/// Arithmetic mean (1/n) Σ x_i; NaN when `x` is empty.
double mean(std::span<const double> x);

/// Median of `x` (mean of the two middle values when n is even); NaN when `x` is empty.
double median(std::span<const double> x);

/// Population standard deviation sqrt((1/n) Σ (x_i − x̄)²); NaN when `x` is empty.
double standard_deviation(std::span<const double> x);

/// Smallest and largest value of a signal.
struct ValueRange {
    double min;
    double max;
};

/// min and max of `x`; both NaN when `x` is empty.
ValueRange value_range(std::span<const double> x);

/// True when `x` is empty or its peak-to-peak range is at most 1e-12 of its largest magnitude,
/// i.e. constant up to rounding. Such a signal has neither peaks nor a defined autocorrelation.
bool is_constant(std::span<const double> x);

/// Means of `stride` consecutive samples, y_j = mean(x[j·stride, (j+1)·stride)); an incomplete
/// last block is dropped, so y stays uniformly sampled with spacing stride·Δ. stride 0 is 1.
std::vector<double> block_average(std::span<const double> x, std::size_t stride);

/// Vertex of the parabola through (−1, left), (0, centre), (1, right), clamped to [−0.5, 0.5];
/// 0 when the three points do not curve downwards (no interior maximum).
double parabola_vertex(double left, double centre, double right);

/// One local maximum of a signal, see find_peaks().
struct Peak {
    std::size_t index;  ///< sample of the maximum (the middle sample of a flat top)
    double offset;      ///< vertex of the parabola through samples index−1..index+1, relative to
                        ///< index, in [−0.5, 0.5]; 0 for a flat top
    double prominence;  ///< height of the peak above the higher of its two bases
};

/// Local maxima of `x` whose prominence is at least `min_prominence`, in increasing index order.
///
/// A local maximum is a sample (or a run of equal samples) strictly higher than both neighbours;
/// the first and last samples never are. Its prominence is x_peak − max(b_left, b_right), where
/// b_left is the minimum of x between the peak and the nearest strictly higher sample on the left
/// (or the start of the signal), and b_right likewise on the right. Computed in O(n) with a
/// monotonic stack, so there is no quadratic cost on long series.
std::vector<Peak> find_peaks(std::span<const double> x, double min_prominence);

/// Autocorrelation of a uniformly sampled signal as the correlation coefficient between the
/// signal and its copy shifted by k samples: with a_i = x_i and b_i = x_{i+k}, i < m = n − k,
///   r(k) = Σ (a_i − ā)(b_i − b̄) / sqrt(Σ (a_i − ā)² · Σ (b_i − b̄)²).
/// Unlike c(k)/c(0), this is exactly 1 at a lag of one period of a periodic signal however many
/// periods the record holds, so the maximum is not pulled off the period. The sums over a and
/// b come from prefix sums; only Σ a_i b_i costs O(m), and lags are evaluated on demand so a
/// caller can stop as soon as it has what it needs.
class Autocorrelation {
  public:
    /// Keeps a mean-free copy of `x` and its prefix sums.
    explicit Autocorrelation(std::span<const double> x);

    /// False when n < 2 or `x` is constant (see is_constant()): r is then undefined.
    bool defined() const { return !centred_.empty(); }

    /// Number of samples n; valid lags are 0 … n−2.
    std::size_t size() const { return centred_.size(); }

    /// r(lag); NaN when !defined(), lag > n − 2, or either shifted segment is constant.
    double operator()(std::size_t lag) const;

  private:
    std::vector<double> centred_;  ///< x_i − x̄
    std::vector<double> sum_;      ///< sum_[i] = Σ_{j<i} (x_j − x̄)
    std::vector<double> sum_sq_;   ///< sum_sq_[i] = Σ_{j<i} (x_j − x̄)²
};

}  // namespace tribosph::analysis
