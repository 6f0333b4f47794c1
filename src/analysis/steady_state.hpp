#pragma once

// Steady-state statistics of a friction series (docs/outputs.md "Steady window and error bars"):
// where a start transient ends, how long the signal stays correlated, and a 95 % interval of a mean
// from batch means. Every function accepts short input and answers NaN / 0 instead of failing.

#include <cstddef>
#include <span>
#include <vector>

namespace tribosph::analysis {

/// The MSER truncation (White 1997, "marginal standard error rule") of a series y_0 … y_{n−1}:
/// the d in [0, n/2] that minimises Σ_{j≥d} (y_j − ȳ_d)² / (n − d)², ȳ_d the mean of y_d …;
/// the samples before it are the transient. 0 for n < 4.
std::size_t mser_truncation(std::span<const double> y);

/// The integrated autocorrelation time τ = ½ + Σ_{k=1}^{M} ρ(k) of y in samples (½ for
/// independent samples), with ρ(k) = c(k)/c(0) and Sokal's window: the smallest M ≥ 5 τ(M).
/// NaN when y is constant or shorter than 4, or when no window up to n/4 satisfies M ≥ 5 τ
/// (the series is correlated over more than a twentieth of its length).
double integrated_autocorrelation_time(std::span<const double> y);

/// The 0.975 quantile of Student's t distribution with `dof` degrees of freedom (≥ 1; NaN for
/// 0): tabulated to 10 digits up to 8, then the Cornish–Fisher expansion about the normal
/// quantile to ν⁻⁴ (within 1.4e-5 at ν = 9, 3e-7 at 19).
double student_t_975(std::size_t dof);

/// Batch means of y: consecutive batches of `batch` samples (an incomplete last one dropped).
struct BatchMeans {
    std::size_t batches = 0;
    double mean = 0.0;     ///< mean of the batch means (NaN with no batch)
    double stderr_ = 0.0;  ///< sample standard deviation of the batch means / sqrt(batches)
    double ci95 = 0.0;     ///< half-width of the 95 % interval: t_{0.975, batches−1} stderr_
};

/// The batch means of y in batches of `batch` samples; stderr_ and ci95 are NaN with fewer than
/// `min_batches` batches (never an error bar from 2 numbers).
BatchMeans batch_means(std::span<const double> y, std::size_t batch, std::size_t min_batches);

/// The ratio estimator of ȳ / x̄ over batch means (Cochran, "Sampling Techniques", §6.3): the
/// batch means y_b, x_b of consecutive batches of `batch` samples of y and x, R = Σ y_b / Σ x_b,
/// and from the residuals d_b = y_b − R x_b (the linearised ratio) the standard error
/// s_d / (sqrt(B) |x̄_b|), s_d their sample standard deviation; ci95 = t_{0.975, B−1} stderr_.
struct RatioOfBatchMeans {
    std::size_t batches = 0;
    double ratio = 0.0;    ///< Σ y_b / Σ x_b (NaN with no batch or Σ x_b = 0)
    double stderr_ = 0.0;  ///< NaN: see ratio_of_batch_means()
    double ci95 = 0.0;
};

/// The ratio estimator of y and x (of equal length) in batches of `batch` samples; stderr_ and
/// ci95 are NaN with fewer than `min_batches` batches, and where the denominator's own 95 %
/// interval holds zero (|x̄_b| ≤ t s_x / sqrt(B)): there the ratio is unbounded (Fieller's
/// interval is the whole line) and no linearised error bar is honest.
RatioOfBatchMeans ratio_of_batch_means(std::span<const double> y, std::span<const double> x,
                                       std::size_t batch, std::size_t min_batches);

}  // namespace tribosph::analysis
