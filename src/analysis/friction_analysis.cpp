#include "analysis/friction_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <span>
#include <tuple>
#include <utility>

#include "analysis/energy_ledger.hpp"
#include "analysis/signal_stats.hpp"
#include "analysis/steady_state.hpp"
#include "analysis/stick_slip.hpp"

namespace tribosph::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Relative deviation from the regular spacing above which the last row counts as irregular.
constexpr double kIrregularLastRow = 1e-6;

/// Rows [begin, end) of the series.
struct RowRange {
    std::size_t begin = 0;
    std::size_t end = 0;
    std::size_t size() const { return end - begin; }
};

/// The rows of `column` in `rows`; empty when the column is missing (length != n_rows).
std::span<const double> rows_of(const std::vector<double>& column, std::size_t n_rows,
                                RowRange rows) {
    if (column.size() != n_rows) return {};
    return std::span<const double>(column).subspan(rows.begin, rows.size());
}

/// First row at or after sliding distance `start` (up to `tol`), or sliding.size(); the sliding
/// distance never decreases, so a binary search finds it.
std::size_t first_row_at(std::span<const double> sliding, double start, double tol) {
    const auto it = std::lower_bound(sliding.begin(), sliding.end(), start - tol);
    return static_cast<std::size_t>(it - sliding.begin());
}

/// a / b, NaN when b is zero or either is not finite.
double ratio(double a, double b) {
    if (b == 0.0 || !std::isfinite(a) || !std::isfinite(b)) return kNaN;
    return a / b;
}

/// Half the peak-to-peak range of x; NaN when empty.
double amplitude(std::span<const double> x) {
    const ValueRange r = value_range(x);
    return 0.5 * (r.max - r.min);
}

/// Change of a cumulative column from the first to the last row; NaN when empty.
double change(const std::vector<double>& column) {
    return column.empty() ? kNaN : column.back() - column.front();
}

/// Number of leading rows of `sliding` that are uniformly spaced: all of them, or all but the
/// last when the last step is shorter or longer than the others (SPEC §9 output rows).
std::size_t uniform_rows(std::span<const double> sliding) {
    const std::size_t n = sliding.size();
    if (n < 3) return n;
    const double regular = sliding[n - 2] - sliding[n - 3];
    const double last = sliding[n - 1] - sliding[n - 2];
    return std::abs(last - regular) > kIrregularLastRow * std::abs(regular) ? n - 1 : n;
}

/// Sample spacing of uniformly spaced rows; NaN with fewer than two.
double spacing(std::span<const double> sliding) {
    if (sliding.size() < 2) return kNaN;
    return (sliding.back() - sliding.front()) / static_cast<double>(sliding.size() - 1);
}

/// Fills the energy-budget fields from first to last row (SPEC §6).
void energy_budget(const EnergySeries& e, FrictionSummary& s) {
    s.delta_kinetic_J = change(e.kinetic_J);
    s.delta_internal_J = change(e.internal_J);
    s.delta_spring_J = change(e.spring_J);
    s.work_drive_J = change(e.work_drive_J);
    s.work_dissipation_J = change(e.work_dissipation_J);
    s.work_load_J = change(e.work_load_J);
    s.work_interface_J = change(e.work_interface_J);
    s.heat_viscosity_J = change(e.heat_viscosity_J);

    s.energy_balance_error =
        energy_balance(s.delta_kinetic_J, s.delta_internal_J, s.delta_spring_J, s.work_drive_J,
                       s.work_dissipation_J, s.work_load_J, s.work_interface_J)
            .error();
}

/// Change of a column from row b to row e; NaN when the column is missing.
double change(const std::vector<double>& column, std::size_t n_rows, std::size_t b, std::size_t e) {
    return column.size() == n_rows ? column[e] - column[b] : kNaN;
}

/// The energy per a_CG of sliding from row b to row e (see FrictionSummary).
void energy_per_a_cg(const EnergySeries& e, std::span<const double> sliding, std::size_t b,
                     std::size_t end, double a_cg, FrictionSummary& s) {
    const std::size_t n = sliding.size();
    if (end <= b || !(a_cg > 0.0)) return;
    const double periods = (sliding[end] - sliding[b]) / a_cg;
    if (!(periods > 0.0)) return;
    const auto per = [&](const std::vector<double>& column) {
        return change(column, n, b, end) / periods;
    };
    const double heat = per(e.heat_viscosity_J);
    s.drive_work_per_a_cg_J = per(e.work_drive_J);
    s.load_work_per_a_cg_J = per(e.work_load_J);
    s.interface_loss_per_a_cg_J = -per(e.work_interface_J);
    s.damping_loss_per_a_cg_J = -per(e.work_dissipation_J);
    s.viscous_heat_per_a_cg_J = heat;
    s.stored_per_a_cg_J = per(e.kinetic_J) + per(e.spring_J) + per(e.internal_J) - heat;
}

/// The row boundaries of consecutive units of `length` in sliding distance from `start` to
/// `end`: units k = 0 … returned.size() − 2 hold rows [b[k], b[k + 1]); empty when no whole unit
/// fits or a unit holds no row.
std::vector<std::size_t> unit_rows(std::span<const double> sliding, double start, double end,
                                   double length, double tol) {
    if (!(length > 0.0) || !(end > start)) return {};
    const auto units = static_cast<std::size_t>(std::floor((end - start) / length + 1e-9));
    std::vector<std::size_t> bounds;
    for (std::size_t k = 0; k <= units; ++k) {
        bounds.push_back(first_row_at(sliding, start + static_cast<double>(k) * length, tol));
        if (k > 0 && bounds[k] <= bounds[k - 1]) return {};
    }
    return units > 0 ? bounds : std::vector<std::size_t>{};
}

/// The mean of `x` over each unit of `bounds`; empty when `x` is missing.
std::vector<double> unit_means(const std::vector<double>& x, std::size_t n_rows,
                               const std::vector<std::size_t>& bounds) {
    std::vector<double> means;
    if (x.size() != n_rows) return means;
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k)
        means.push_back(
            mean(std::span<const double>(x).subspan(bounds[k], bounds[k + 1] - bounds[k])));
    return means;
}

/// What stays stored in the system, E_kin + E_spring + E_int − Q_visc, per row; empty when a
/// column is missing.
std::vector<double> stored_energy(const EnergySeries& e, std::size_t n) {
    std::vector<double> stored;
    if (e.kinetic_J.size() != n || e.spring_J.size() != n || e.internal_J.size() != n ||
        e.heat_viscosity_J.size() != n)
        return stored;
    for (std::size_t i = 0; i < n; ++i)
        stored.push_back(e.kinetic_J[i] + e.spring_J[i] + e.internal_J[i] - e.heat_viscosity_J[i]);
    return stored;
}

/// What the system holds, the stored energy less the load's work (the load's potential energy:
/// the load is a constant force), per row; empty when a column is missing.
std::vector<double> held_energy(const EnergySeries& e, std::size_t n) {
    std::vector<double> held = stored_energy(e, n);
    if (held.empty() || e.work_load_J.size() != n) return {};
    for (std::size_t i = 0; i < n; ++i) held[i] -= e.work_load_J[i];
    return held;
}

/// What the losses have taken, −W_interface − W_dissipation + Q_visc (cumulative), per row;
/// empty when a column is missing.
std::vector<double> lost_energy(const EnergySeries& e, std::size_t n) {
    std::vector<double> lost;
    if (e.work_interface_J.size() != n || e.work_dissipation_J.size() != n ||
        e.heat_viscosity_J.size() != n)
        return lost;
    for (std::size_t i = 0; i < n; ++i)
        lost.push_back(-e.work_interface_J[i] - e.work_dissipation_J[i] + e.heat_viscosity_J[i]);
    return lost;
}

/// The change per a_CG of `column` over each unit of `bounds` (from a unit's first row to the
/// next unit's first row); empty when the column is missing.
std::vector<double> unit_rates(const std::vector<double>& column, std::span<const double> sliding,
                               const std::vector<std::size_t>& bounds, double a_cg) {
    std::vector<double> rates;
    if (column.size() != sliding.size() || !(a_cg > 0.0)) return rates;
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
        const std::size_t b = bounds[k], e = std::min(bounds[k + 1], sliding.size() - 1);
        const double travel = (sliding[e] - sliding[b]) / a_cg;
        if (!(travel > 0.0)) return {};
        rates.push_back((column[e] - column[b]) / travel);
    }
    return rates;
}

/// The start of the window by the MSER rule (see AnalysisParams): the later of the truncations
/// of the unit means of the CoF and of the stored energy, units of `unit` from `earliest`.
double mser_start(const FrictionSeries& series, const EnergySeries& energy, double earliest,
                  double unit, double tol) {
    const std::span<const double> sliding(series.sliding_m);
    const std::size_t n = sliding.size();
    const std::vector<std::size_t> bounds = unit_rows(sliding, earliest, sliding.back(), unit, tol);
    if (bounds.empty()) return earliest;
    const std::size_t d =
        std::max(mser_truncation(unit_means(series.cof, n, bounds)),
                 mser_truncation(unit_means(stored_energy(energy, n), n, bounds)));
    return earliest + static_cast<double>(d) * unit;
}

/// The integrated autocorrelation time of `units` (see integrated_autocorrelation_time), ½ where
/// they are constant up to rounding of `scale` (or missing: they then set no block length).
double correlation_time(const std::vector<double>& units, double scale) {
    if (units.empty()) return 0.5;
    const ValueRange r = value_range(units);
    if (r.max - r.min <= 1e-12 * scale) return 0.5;
    return integrated_autocorrelation_time(units);
}

/// y_u − ratio x_u per unit and the largest magnitude of the two terms (the linearised ratio
/// estimator's residual, whose correlation sets the block length); empty when either is missing.
std::pair<std::vector<double>, double> residuals(const std::vector<double>& y,
                                                 const std::vector<double>& x, double ratio) {
    std::pair<std::vector<double>, double> out{{}, 0.0};
    if (y.size() != x.size() || !std::isfinite(ratio)) return out;
    for (std::size_t u = 0; u < y.size(); ++u) {
        out.first.push_back(y[u] - ratio * x[u]);
        out.second = std::max({out.second, std::abs(y[u]), std::abs(ratio * x[u])});
    }
    return out;
}

/// The half-width of the drive CoF's 95 % interval (see FrictionSummary): the drive's work over
/// the units of `bounds` is what the losses took in them plus the change of what the system
/// holds between their ends. The losses per a_CG of each unit (`losses`) give the ratio
/// estimator's interval over a_CG F_nor (`nor_travel`); the change of the held energy, one
/// difference of two values far apart, adds t sqrt(2) σ over the travel in a_CG (σ the held
/// energy's spread over the units' rows), in quadrature. Without the energy ledger, NaN.
double drive_cof_interval(const std::vector<double>& losses, const std::vector<double>& nor_travel,
                          const std::vector<double>& held, std::span<const double> sliding,
                          const std::vector<std::size_t>& bounds, std::size_t block,
                          const AnalysisParams& params) {
    if (losses.empty() || held.empty()) return kNaN;
    const RatioOfBatchMeans bulk =
        ratio_of_batch_means(losses, nor_travel, block, params.min_blocks);
    if (!std::isfinite(bulk.ci95)) return kNaN;
    const std::size_t b = bounds.front(), e = bounds.back();
    const double travel = (sliding[e] - sliding[b]) / params.a_cg_m;
    const double spread = standard_deviation(std::span<const double>(held).subspan(b, e - b));
    const double ends = student_t_975(bulk.batches - 1) * std::sqrt(2.0) * spread /
                        (travel * std::abs(mean(nor_travel)));
    return std::hypot(bulk.ci95, ends);
}

/// Fills the batch-means error bars over the cut window [start, end) (see FrictionSummary).
void error_bars(const FrictionSeries& series, const EnergySeries& energy,
                const AnalysisParams& params, double unit, double tol, FrictionSummary& s) {
    const std::span<const double> sliding(series.sliding_m);
    const std::size_t n = sliding.size();
    const std::vector<std::size_t> bounds =
        unit_rows(sliding, s.window_start_m, s.window_end_m, unit, tol);
    if (bounds.empty()) return;
    const std::vector<double> cof = unit_means(series.cof, n, bounds);
    const std::vector<double> fri = unit_means(series.F_fri_N, n, bounds);
    const std::vector<double> nor = unit_means(series.F_nor_N, n, bounds);
    const std::vector<double> losses =
        unit_rates(lost_energy(energy, n), sliding, bounds, params.a_cg_m);
    std::vector<double> nor_travel(nor.size());  // a_CG F_nor: the drive CoF's denominator
    std::transform(nor.begin(), nor.end(), nor_travel.begin(),
                   [&](double f) { return params.a_cg_m * f; });
    s.mean_cof_periods = bounds.size() - 1;

    // The longest correlation of the series whose batch means give the intervals; a perfect
    // periodic modulation has independent unit means.
    const auto [fri_residual, fri_scale] = residuals(fri, nor, s.ratio_of_means_cof);
    const auto [loss_residual, loss_scale] = residuals(losses, nor_travel, s.drive_cof);
    const double cof_tau =
        s.F_nor_near_zero || is_constant(cof) ? 0.5 : integrated_autocorrelation_time(cof);
    double tau = cof_tau;
    for (const double t :
         {correlation_time(fri_residual, fri_scale), correlation_time(loss_residual, loss_scale)})
        tau = std::isnan(tau) || std::isnan(t) ? kNaN : std::max(tau, t);
    s.correlation_length_m = tau * unit;
    const std::size_t units = s.mean_cof_periods;
    // Independent units (τ = ½) need blocks of one; correlated ones k (τ − ½) more.
    const std::size_t block =
        std::isfinite(tau)
            ? 1 + static_cast<std::size_t>(
                      std::ceil(params.block_correlation_times * std::max(0.0, tau - 0.5) - 1e-9))
            : units;
    s.block_length_m = static_cast<double>(block) * unit;
    const auto bars = [&](const std::vector<double>& values) {
        return batch_means(values, block, params.min_blocks);
    };
    const BatchMeans c = bars(cof);
    s.blocks = c.batches;
    if (!s.F_nor_near_zero) {
        s.mean_cof_stderr = c.stderr_;
        s.mean_cof_ci95 = c.ci95;
    }
    s.ratio_of_means_cof_ci95 = ratio_of_batch_means(fri, nor, block, params.min_blocks).ci95;
    s.drive_cof_ci95 = drive_cof_interval(losses, nor_travel, held_energy(energy, n), sliding,
                                          bounds, block, params);
    s.mean_F_fri_ci95_N = bars(fri).ci95;
    s.mean_contact_area_ci95_m2 = bars(unit_means(series.contact_area_m2, n, bounds)).ci95;
    s.mean_contact_pressure_ci95_Pa = bars(unit_means(series.contact_pressure_Pa, n, bounds)).ci95;
    const auto rate_bars = [&](const std::vector<double>& column) {
        return bars(unit_rates(column, sliding, bounds, params.a_cg_m)).ci95;
    };
    s.interface_loss_per_a_cg_ci95_J = rate_bars(energy.work_interface_J);
    s.damping_loss_per_a_cg_ci95_J = rate_bars(energy.work_dissipation_J);
    s.viscous_heat_per_a_cg_ci95_J = rate_bars(energy.heat_viscosity_J);
    s.stored_per_a_cg_ci95_J = rate_bars(stored_energy(energy, n));
}

/// The steady-state check of the budget over the window (see FrictionSummary).
void steady_energy_check(const AnalysisParams& params, FrictionSummary& s) {
    const double input = s.drive_work_per_a_cg_J + s.load_work_per_a_cg_J;
    const double losses =
        s.interface_loss_per_a_cg_J + s.damping_loss_per_a_cg_J + s.viscous_heat_per_a_cg_J;
    const double flow = std::max(std::abs(input), std::abs(losses));
    s.stored_fraction = ratio(s.stored_per_a_cg_J, flow);
    s.steady_energy_known = std::isfinite(s.stored_fraction);
    s.steady_energy =
        s.steady_energy_known && std::abs(s.stored_fraction) <= params.steady_energy_tolerance;
}

/// JSON number, or null for NaN and ±inf.
nlohmann::ordered_json number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

FrictionSummary analyze_friction(const FrictionSeries& series, const EnergySeries& energy,
                                 const AnalysisParams& params, double drive_velocity_m_s) {
    FrictionSummary s;
    energy_budget(energy, s);

    const std::span<const double> sliding(series.sliding_m);
    const std::size_t n = sliding.size();
    const double earliest = params.steady_start_m >= 0.0 ? params.steady_start_m : params.a_cg_m;
    double start = params.window_start == "fixed" ? params.fixed_start_m : earliest;
    s.window_start_rule = params.window_start;
    s.window_start_m = start;
    if (n == 0 || !std::isfinite(start)) return s;
    const double tol = 1e-9 * std::abs(sliding.back() - sliding.front());
    const auto period_from = [&](std::size_t first) {
        const std::span<const double> fri = rows_of(series.F_fri_N, n, {first, n});
        if (fri.empty()) return PeakPeriod{};
        const ValueRange r = value_range(fri);
        return peak_period(sliding.subspan(first), fri, params.min_prominence * (r.max - r.min));
    };
    if (params.window_start == "mser") {
        // Units of the period found from the earliest start on (of a_CG without one).
        const double p = period_from(first_row_at(sliding, earliest, tol)).period;
        start = mser_start(series, energy, earliest, p > 0.0 ? p : params.a_cg_m, tol);
        s.window_start_m = start;
    }

    // Steady window before the cut: peaks and period (SPEC §6).
    RowRange window{first_row_at(sliding, start, tol), n};
    if (window.size() == 0) return s;
    s.window_start_m = sliding[window.begin];
    s.window_end_m = sliding.back();

    if (!rows_of(series.F_fri_N, n, window).empty()) {
        const PeakPeriod peaks = period_from(window.begin);
        s.n_peaks = peaks.n_peaks;
        s.stick_slip_period_m = peaks.period;
        s.stick_slip_period_spread_m = peaks.spread;
        s.period_over_a_cg = params.a_cg_m > 0.0 ? peaks.period / params.a_cg_m : kNaN;
    }

    // Cut to a whole number of periods from the window's first row.
    const double period = s.stick_slip_period_m;
    if (period > 0.0) {
        const double whole = std::floor((sliding.back() - s.window_start_m) / period);
        if (whole >= 1.0) {
            s.window_end_m = s.window_start_m + whole * period;
            window.end = std::max(window.begin + 1, first_row_at(sliding, s.window_end_m, tol));
        }
    }
    s.window_samples = window.size();

    const auto cut = [&](const std::vector<double>& column) { return rows_of(column, n, window); };
    s.mean_F_fri_N = mean(cut(series.F_fri_N));
    s.mean_F_nor_N = mean(cut(series.F_nor_N));
    s.ratio_of_means_cof = ratio(s.mean_F_fri_N, s.mean_F_nor_N);
    s.F_nor_min_N = value_range(cut(series.F_nor_N)).min;
    s.F_nor_near_zero = std::isfinite(s.mean_F_nor_N) &&
                        (!(s.mean_F_nor_N > 0.0) ||
                         s.F_nor_min_N < params.near_zero_F_nor_fraction * s.mean_F_nor_N);
    s.F_fri_amplitude_N = amplitude(cut(series.F_fri_N));

    const std::span<const double> cof = cut(series.cof);
    s.mean_cof = mean(cof);
    std::vector<double> abs_cof(cof.size());
    std::transform(cof.begin(), cof.end(), abs_cof.begin(), [](double c) { return std::abs(c); });
    s.mean_abs_cof = mean(abs_cof);
    s.cof_amplitude = amplitude(cof);

    s.mean_contact_area_m2 = mean(cut(series.contact_area_m2));
    s.mean_contact_pressure_Pa = mean(cut(series.contact_pressure_Pa));
    const ValueRange vx = value_range(cut(series.bottom_vx_m_s));
    s.bottom_vx_min_m_s = vx.min;
    s.bottom_vx_max_m_s = vx.max;
    s.stick_slip = vx.min < 0.5 * drive_velocity_m_s && s.n_peaks >= 2;
    const std::span<const double> bottom_vx = cut(series.bottom_vx_m_s);
    if (!bottom_vx.empty())
        s.stick_fraction = static_cast<double>(std::count_if(
                               bottom_vx.begin(), bottom_vx.end(),
                               [&](double v) { return v < 0.5 * drive_velocity_m_s; })) /
                           static_cast<double>(bottom_vx.size());

    energy_per_a_cg(energy, sliding, window.begin, std::min(window.end, n - 1), params.a_cg_m, s);
    s.drive_cof = ratio(s.drive_work_per_a_cg_J, params.a_cg_m * s.mean_F_nor_N);
    error_bars(series, energy, params, period > 0.0 ? period : params.a_cg_m, tol, s);
    steady_energy_check(params, s);

    // Autocorrelation needs uniform samples: leave out an irregular last row.
    const RowRange uniform{window.begin, std::min(window.end, uniform_rows(sliding))};
    const std::span<const double> fri_uniform = rows_of(series.F_fri_N, n, uniform);
    s.autocorr_period_m = autocorrelation_period(
        fri_uniform, spacing(sliding.subspan(uniform.begin, uniform.size())));
    return s;
}

nlohmann::ordered_json to_json(const FrictionSummary& s) {
    return {
        {"ratio_of_means_cof", number(s.ratio_of_means_cof)},
        {"ratio_of_means_cof_ci95", number(s.ratio_of_means_cof_ci95)},
        {"drive_cof", number(s.drive_cof)},
        {"drive_cof_ci95", number(s.drive_cof_ci95)},
        {"F_nor_near_zero", s.F_nor_near_zero},
        {"F_nor_min_N", number(s.F_nor_min_N)},
        {"window_start_m", number(s.window_start_m)},
        {"window_end_m", number(s.window_end_m)},
        {"window_samples", s.window_samples},
        {"mean_cof", number(s.mean_cof)},
        {"mean_abs_cof", number(s.mean_abs_cof)},
        {"mean_F_fri_N", number(s.mean_F_fri_N)},
        {"mean_F_nor_N", number(s.mean_F_nor_N)},
        {"cof_amplitude", number(s.cof_amplitude)},
        {"F_fri_amplitude_N", number(s.F_fri_amplitude_N)},
        {"stick_slip_period_m", number(s.stick_slip_period_m)},
        {"stick_slip_period_spread_m", number(s.stick_slip_period_spread_m)},
        {"n_peaks", s.n_peaks},
        {"autocorr_period_m", number(s.autocorr_period_m)},
        {"period_over_a_cg", number(s.period_over_a_cg)},
        {"bottom_vx_min_m_s", number(s.bottom_vx_min_m_s)},
        {"bottom_vx_max_m_s", number(s.bottom_vx_max_m_s)},
        {"mean_contact_area_m2", number(s.mean_contact_area_m2)},
        {"mean_contact_area_ci95_m2", number(s.mean_contact_area_ci95_m2)},
        {"mean_contact_pressure_Pa", number(s.mean_contact_pressure_Pa)},
        {"mean_contact_pressure_ci95_Pa", number(s.mean_contact_pressure_ci95_Pa)},
        {"stick_slip", s.stick_slip},
        {"stick_fraction", number(s.stick_fraction)},
        {"window_start_rule", s.window_start_rule},
        {"mean_cof_stderr", number(s.mean_cof_stderr)},
        {"mean_cof_periods", s.mean_cof_periods},
        {"correlation_length_m", number(s.correlation_length_m)},
        {"block_length_m", number(s.block_length_m)},
        {"blocks", s.blocks},
        {"mean_cof_ci95", number(s.mean_cof_ci95)},
        {"mean_F_fri_ci95_N", number(s.mean_F_fri_ci95_N)},
        {"interface_loss_per_a_cg_ci95_J", number(s.interface_loss_per_a_cg_ci95_J)},
        {"damping_loss_per_a_cg_ci95_J", number(s.damping_loss_per_a_cg_ci95_J)},
        {"viscous_heat_per_a_cg_ci95_J", number(s.viscous_heat_per_a_cg_ci95_J)},
        {"stored_per_a_cg_ci95_J", number(s.stored_per_a_cg_ci95_J)},
        {"drive_work_per_a_cg_J", number(s.drive_work_per_a_cg_J)},
        {"load_work_per_a_cg_J", number(s.load_work_per_a_cg_J)},
        {"interface_loss_per_a_cg_J", number(s.interface_loss_per_a_cg_J)},
        {"damping_loss_per_a_cg_J", number(s.damping_loss_per_a_cg_J)},
        {"viscous_heat_per_a_cg_J", number(s.viscous_heat_per_a_cg_J)},
        {"stored_per_a_cg_J", number(s.stored_per_a_cg_J)},
        {"stored_fraction", number(s.stored_fraction)},
        {"steady_energy", s.steady_energy_known ? nlohmann::ordered_json(s.steady_energy)
                                                : nlohmann::ordered_json(nullptr)},
        {"delta_kinetic_J", number(s.delta_kinetic_J)},
        {"delta_internal_J", number(s.delta_internal_J)},
        {"delta_spring_J", number(s.delta_spring_J)},
        {"work_drive_J", number(s.work_drive_J)},
        {"work_dissipation_J", number(s.work_dissipation_J)},
        {"work_load_J", number(s.work_load_J)},
        {"work_interface_J", number(s.work_interface_J)},
        {"heat_viscosity_J", number(s.heat_viscosity_J)},
        {"energy_balance_error", number(s.energy_balance_error)},
    };
}

}  // namespace tribosph::analysis
