#pragma once

// Stick-slip period estimates of SPEC §6: the spacing of successive friction-force maxima, and a
// second, independent estimate from the autocorrelation of the signal. The paper reports a
// period equal to the CG lattice constant a_CG.

#include <cstddef>
#include <limits>
#include <span>

namespace tribosph::analysis {

/// Work limit (multiply-adds, ≈ n·n/2 for the worst case of n samples scanned to lag n/2) for
/// autocorrelation_period(). Longer signals are block-averaged first; at this budget signals
/// up to 1e5 samples are used at full resolution.
inline constexpr double kAutocorrelationBudget = 5e9;

/// An autocorrelation lobe whose maximum is below this value of r is taken for noise.
inline constexpr double kMinAutocorrelationLobe = 0.1;

/// Period estimate from the maxima of a signal.
struct PeakPeriod {
    double period = std::numeric_limits<double>::quiet_NaN();  ///< median spacing of maxima
    double spread = std::numeric_limits<double>::quiet_NaN();  ///< std. deviation of spacings
    std::size_t n_peaks = 0;                                   ///< maxima found
};

/// Stick-slip period as the spacing of successive maxima of `signal` (e.g. F_fri, eq. (13))
/// sampled at `position` (sliding distance V t; need not be uniform).
///
/// Maxima are those of find_peaks() with prominence >= `min_prominence` (absolute, in units of
/// the signal); each is placed at its parabolic sub-sample vertex, interpolated linearly in
/// `position`. period = median of the spacings (robust to a missed or doubled peak), spread =
/// their population standard deviation (0 for two peaks). NaN period and spread with fewer than
/// two maxima, for a constant signal, or when the two spans differ in length.
PeakPeriod peak_period(std::span<const double> position, std::span<const double> signal,
                       double min_prominence);

/// Period from the autocorrelation r(k) of a uniformly sampled `signal` with sample `spacing`:
/// the lag of the highest point of the first positive lobe of r after r first falls below zero,
/// refined by a parabola through its neighbours, times `spacing`. Positive lobes whose maximum
/// is below kMinAutocorrelationLobe are skipped as noise. Lags are scanned up to n/2 and the scan
/// stops at the end of the lobe, so the cost is ≈ n·(period in samples) for a periodic signal.
///
/// If n·(n/2) exceeds `op_budget`, the signal is first block-averaged over the smallest stride s
/// that brings (n/s)·(n/s)/2 within budget (the result then has a resolution of s samples).
/// NaN for a constant signal, fewer than 4 samples, no lobe within n/2, or spacing <= 0.
double autocorrelation_period(std::span<const double> signal, double spacing,
                              double op_budget = kAutocorrelationBudget);

}  // namespace tribosph::analysis
