#pragma once

// Analysis of a friction time series (SPEC §6): means over a steady window, stick-slip period
// and regime, and the energy budget. The results are the friction fields of summary.json
// (SPEC §9). This is an observer: it only reads the series.

#include <cstddef>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace tribosph::analysis {

/// Input: one row per output step (uniform spacing in sliding distance, except possibly the last
/// row). Columns whose length differs from sliding_m are treated as missing (their results NaN).
struct FrictionSeries {
    std::vector<double> sliding_m;      ///< V t
    std::vector<double> F_fri_N;        ///< eq. (13): Σ_i (F_spr,i^x + Σ_j F_int,ij^x)
    std::vector<double> F_nor_N;        ///< eq. (14): Σ_i (F_spr,i^z + Σ_j F_int,ij^z)
    std::vector<double> cof;            ///< eq. (15): F_fri / F_nor
    std::vector<double> bottom_vx_m_s;  ///< mean x-velocity of the slider's lowest layer
    /// The real contact area A_r (the slider's surface particles with an interface spring × its
    /// a_CG²) and the mean contact pressure L / A_r; optional (older series lack them).
    std::vector<double> contact_area_m2, contact_pressure_Pa;
};

/// Cumulative energies, one row per output step, all in J.
struct EnergySeries {
    std::vector<double> kinetic_J, internal_J, spring_J;  ///< states
    /// Cumulative work done ON the particles by each external force (drive = work of the
    /// Prandtl–Tomlinson springs' moving anchors, eq. (11); dissipation eq. (10); normal load;
    /// interface springs eq. (12)).
    std::vector<double> work_drive_J, work_dissipation_J, work_load_J, work_interface_J;
    /// Cumulative artificial-viscosity heating (part of internal_J; reported, not in the balance).
    std::vector<double> heat_viscosity_J;
};

struct AnalysisParams {
    double a_cg_m = std::numeric_limits<double>::quiet_NaN();  ///< CG lattice constant
    double steady_start_m = -1.0;  ///< earliest start of the window; < 0 means one a_CG (SPEC §6)
    /// Where the window starts: "one_a_cg" at steady_start_m, "mser" where the start transient
    /// ends (from steady_start_m on), "fixed" at fixed_start_m (analysis.window_start).
    std::string window_start = "one_a_cg";
    double fixed_start_m = 0.0;
    std::size_t min_blocks = 10;           ///< fewest blocks for an error bar
    double block_correlation_times = 8.0;  ///< blocks of 1 + ceil(this × (τ − ½)) units
    double steady_energy_tolerance = 0.05;
    double min_prominence = 0.25;  ///< a peak must stand out by this fraction of the window's
                                   ///< peak-to-peak range of F_fri
    /// The CoF signal (15) counts as carried by spikes (F_nor_near_zero) where F_nor's minimum
    /// over the window falls below this fraction of its mean.
    double near_zero_F_nor_fraction = 0.1;
};

struct FrictionSummary {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    /// Steady window: sliding distance of its first row (the requested start if it is empty),
    /// its end (exclusive when cut to whole periods, else the last row; NaN if empty), rows.
    double window_start_m = kNaN, window_end_m = kNaN;
    std::size_t window_samples = 0;
    /// The headline friction coefficients, each with the half-width of its 95 % interval (NaN
    /// with fewer than min_blocks blocks or where the denominator's own interval holds zero):
    /// ratio_of_means_cof = ⟨F_fri⟩/⟨F_nor⟩ of eqs. (13)–(14) over the window, its interval the
    /// ratio estimator over the batch-means blocks below (steady_state.hpp); and drive_cof = the
    /// drive's work per a_CG over a_CG ⟨F_nor⟩ (the mean force the anchors of (11) pull with,
    /// over the normal force). The drive's work over the window is what the losses (interface,
    /// damping, viscous heat) took in it plus the change of what the system holds (E_kin +
    /// E_spring + E_int − Q_visc − W_load) between its ends: the held energy's change per block
    /// telescopes (consecutive blocks share an end), so the batch means of the drive's work
    /// would count the spring energy's swing once per block where the window's mean has it once.
    /// drive_cof_ci95 is the ratio estimator's interval of the losses per block over a_CG F_nor,
    /// with t sqrt(2) σ_held / (travel a_CG ⟨F_nor⟩) of the two ends in quadrature (NaN without
    /// the energy columns).
    double ratio_of_means_cof_ci95 = kNaN, drive_cof = kNaN, drive_cof_ci95 = kNaN;
    /// F_nor's minimum over the window, and whether it falls below near_zero_F_nor_fraction of
    /// its mean (or the mean is not positive): then the CoF signal (15) passes through a pole, its
    /// mean is carried by a few spikes, and mean_cof has no interval (mean_cof_stderr and
    /// mean_cof_ci95 NaN).
    double F_nor_min_N = kNaN;
    bool F_nor_near_zero = false;
    /// Means over the window; amplitudes are half the peak-to-peak range in the window.
    double mean_cof = kNaN, ratio_of_means_cof = kNaN, mean_abs_cof = kNaN, mean_F_fri_N = kNaN,
           mean_F_nor_N = kNaN, cof_amplitude = kNaN;
    double F_fri_amplitude_N = kNaN;
    /// Median spacing (sliding distance) of successive F_fri maxima in the uncut window and the
    /// standard deviation of the spacings; NaN if < 2 peaks.
    double stick_slip_period_m = kNaN, stick_slip_period_spread_m = kNaN;
    std::size_t n_peaks = 0;  ///< F_fri maxima found in the uncut window
    /// From the autocorrelation of F_fri (first maximum after the first zero crossing), NaN if
    /// none.
    double autocorr_period_m = kNaN;
    double period_over_a_cg = kNaN;                             ///< stick_slip_period_m / a_cg_m
    double bottom_vx_min_m_s = kNaN, bottom_vx_max_m_s = kNaN;  ///< over the window
    /// The window's mean real contact area and mean contact pressure, each with the half-width
    /// of its 95 % interval from the batch-means blocks below (NaN without the columns).
    double mean_contact_area_m2 = kNaN, mean_contact_area_ci95_m2 = kNaN;
    double mean_contact_pressure_Pa = kNaN, mean_contact_pressure_ci95_Pa = kNaN;
    /// True if bottom_vx_min < 0.5 V_drive and there are >= 2 peaks (the slider bottom stops and
    /// jumps); false for a smooth modulation at nearly constant velocity.
    bool stick_slip = false;
    /// Fraction of the window's rows (of its time: rows are evenly spaced in time) in which the
    /// lowest layer's mean x-velocity is below V_drive / 2.
    double stick_fraction = kNaN;
    /// Error bars from batch means (docs/outputs.md "Steady window and error bars"). The window is
    /// cut into mean_cof_periods units of one period (stick_slip_period_m, or a_CG when none was
    /// found); the units are correlated over correlation_length_m (the longest integrated
    /// autocorrelation time, Sokal's window, of the series the intervals are formed from: the
    /// unit means of the CoF unless F_nor_near_zero, and the residuals of the two ratio
    /// estimators, F_fri − R F_nor and the losses per a_CG − R_drive a_CG F_nor; times the
    /// unit; NaN when longer than a twentieth of the window); blocks of block_length_m
    /// (1 + ceil(k (τ − ½)) units, k =
    /// block_correlation_times: one unit when the units are independent, τ = ½, and k times
    /// the excess correlation time more when not) give `blocks` batch means, and each
    /// *_ci95 is the half-width of the 95 % interval t_{0.975, blocks−1} s / sqrt(blocks) of
    /// its mean (s the batch means' sample standard deviation), mean_cof_stderr s / sqrt(blocks).
    /// All of them are NaN with fewer than min_blocks blocks.
    std::string window_start_rule = "one_a_cg";
    std::size_t mean_cof_periods = 0;
    double correlation_length_m = kNaN, block_length_m = kNaN;
    std::size_t blocks = 0;
    double mean_cof_stderr = kNaN, mean_cof_ci95 = kNaN, mean_F_fri_ci95_N = kNaN;
    double interface_loss_per_a_cg_ci95_J = kNaN, damping_loss_per_a_cg_ci95_J = kNaN,
           viscous_heat_per_a_cg_ci95_J = kNaN, stored_per_a_cg_ci95_J = kNaN;
    /// Where the drive's work goes, per a_CG of sliding over the window (the cumulative columns
    /// from its first row to its end, divided by the travel / a_CG): the work of the anchors of
    /// eq. (11) and of the load, what the interface springs (12) and the dissipation (10) take
    /// (−W), the artificial-viscosity heat, and what stays in the system as kinetic, spring and
    /// elastic energy (ΔE_kin + ΔE_spring + ΔE_int − heat: elastic waves, oscillations). They
    /// add up: drive + load = interface + damping + viscous + stored, to energy_balance_error.
    double drive_work_per_a_cg_J = kNaN, load_work_per_a_cg_J = kNaN,
           interface_loss_per_a_cg_J = kNaN, damping_loss_per_a_cg_J = kNaN,
           viscous_heat_per_a_cg_J = kNaN, stored_per_a_cg_J = kNaN;
    /// Steady-state check of the budget over the window: stored_fraction = stored_per_a_cg_J /
    /// the energy flowing through per a_CG (the larger of drive + load and interface + damping
    /// + viscous), and steady_energy = |stored_fraction| ≤ steady_energy_tolerance (NaN / false
    /// with nothing flowing; steady_energy_known says whether it could be decided).
    double stored_fraction = kNaN;
    bool steady_energy = false, steady_energy_known = false;
    /// Energy budget over the whole series (first row to last row).
    double delta_kinetic_J = kNaN, delta_internal_J = kNaN, delta_spring_J = kNaN,
           work_drive_J = kNaN, work_dissipation_J = kNaN, work_load_J = kNaN,
           work_interface_J = kNaN, heat_viscosity_J = kNaN;
    /// |ΔE_kin + ΔE_int + ΔE_spr − (W_drive + W_dis + W_load + W_int)| / max(scale, tiny),
    /// scale = the largest absolute value of these seven terms.
    double energy_balance_error = kNaN;
};

/// Analyses a friction series as SPEC §6 prescribes (see FrictionSummary for each field).
///
/// Steady window: the rows from its start (params.window_start: params.steady_start_m, default
/// one a_CG of sliding; where MSER finds the start transient of the period means of the CoF and
/// of the stored energy ending, from there on; or params.fixed_start_m) to the end.
/// Stick-slip maxima of F_fri are found in that window with prominence >= min_prominence × its
/// peak-to-peak range of F_fri. When a period T was found, the window is cut at its end to the
/// whole number floor(len/T) of periods from its first row (kept whole if less than one period
/// fits), so the means are not biased by a partial period. Means, amplitudes, the bottom-layer
/// velocity extremes, the stick fraction, the energy per a_CG and the autocorrelation period use
/// the cut window; the energy budget uses the whole series. Empty, short or constant series give
/// NaN fields, never an error.
FrictionSummary analyze_friction(const FrictionSeries& series, const EnergySeries& energy,
                                 const AnalysisParams& params, double drive_velocity_m_s);

/// JSON object with exactly the field names of FrictionSummary (NaN and ±inf written as null),
/// for summary.json, the headline friction coefficients and their intervals first.
nlohmann::ordered_json to_json(const FrictionSummary& summary);

}  // namespace tribosph::analysis
