#include "analysis/stick_slip.hpp"

#include <cmath>
#include <vector>

#include "analysis/signal_stats.hpp"

namespace tribosph::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Position of a peak: its sample position moved by the sub-sample offset towards the
/// neighbouring sample (peaks are never at the ends, so both neighbours exist).
double peak_position(std::span<const double> position, const Peak& p) {
    const double here = position[p.index];
    const double neighbour = p.offset >= 0.0 ? position[p.index + 1] : position[p.index - 1];
    return here + std::abs(p.offset) * (neighbour - here);
}

/// Smallest block-average stride s for which (n/s)·(n/s)/2 <= budget.
std::size_t autocorrelation_stride(std::size_t n, double budget) {
    const auto cost = [](std::size_t m) {
        const double md = static_cast<double>(m);
        return md * std::floor(md / 2.0);
    };
    std::size_t s = 1;
    if (cost(n) > budget) {
        s = static_cast<std::size_t>(std::ceil(static_cast<double>(n) / std::sqrt(2.0 * budget)));
        while (s < n && cost(n / s) > budget) ++s;
    }
    return s;
}

}  // namespace

PeakPeriod peak_period(std::span<const double> position, std::span<const double> signal,
                       double min_prominence) {
    PeakPeriod result;
    if (position.size() != signal.size() || is_constant(signal)) return result;
    const std::vector<Peak> peaks = find_peaks(signal, min_prominence);
    result.n_peaks = peaks.size();
    if (peaks.size() < 2) return result;

    std::vector<double> spacings;
    spacings.reserve(peaks.size() - 1);
    double previous = peak_position(position, peaks.front());
    for (std::size_t k = 1; k < peaks.size(); ++k) {
        const double here = peak_position(position, peaks[k]);
        spacings.push_back(here - previous);
        previous = here;
    }
    result.period = median(spacings);
    result.spread = standard_deviation(spacings);
    return result;
}

double autocorrelation_period(std::span<const double> signal, double spacing, double op_budget) {
    if (!(spacing > 0.0) || signal.size() < 4) return kNaN;
    const std::size_t stride = autocorrelation_stride(signal.size(), op_budget);
    const std::vector<double> y = block_average(signal, stride);
    const Autocorrelation r(y);
    if (!r.defined() || y.size() < 4) return kNaN;

    const std::size_t max_lag = y.size() / 2;
    std::vector<double> values{r(0)};  // values[k] = r(k), filled as the scan proceeds
    bool crossed_zero = false;
    std::size_t best = 0;  // lag of the highest point of the current positive lobe, 0 if none
    for (std::size_t k = 1; k <= max_lag; ++k) {
        values.push_back(r(k));
        const double v = values.back();
        if (!crossed_zero) {
            crossed_zero = v < 0.0;
            continue;
        }
        if (v > 0.0) {
            if (best == 0 || v > values[best]) best = k;
            continue;
        }
        if (best != 0 && values[best] >= kMinAutocorrelationLobe) break;  // lobe complete
        best = 0;                                                         // noise lobe
    }
    // The lobe must have been seen to fall again: its highest point may not be the last lag.
    if (best == 0 || best + 1 >= values.size() || values[best] < kMinAutocorrelationLobe) {
        return kNaN;
    }
    const double offset = parabola_vertex(values[best - 1], values[best], values[best + 1]);
    return (static_cast<double>(best) + offset) * static_cast<double>(stride) * spacing;
}

}  // namespace tribosph::analysis
