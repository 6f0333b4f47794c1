#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "analysis/friction_analysis.hpp"

namespace tribosph::analysis {
namespace {

constexpr double kACg = 1e-6;            // a_CG [m]
constexpr double kDx = kACg / 100.0;     // sliding per output row [m]
constexpr double kFNor = 1e-6;           // normal force [N]
constexpr double kV = 100.0;             // drive velocity [m/s]
constexpr std::size_t kPerPeriod = 100;  // rows per a_CG

/// Stick-slip tooth at row phase j/100: a slow rise from 1e-7 N to 3e-7 N over 90 rows and a
/// sudden drop over 10; the maximum is at j = 90.
double tooth_N(std::size_t j) {
    const double p = static_cast<double>(j % kPerPeriod) / kPerPeriod;
    return 1e-7 * (p < 0.9 ? 1.0 + 2.0 * p / 0.9 : 3.0 - 2.0 * (p - 0.9) / 0.1);
}

/// `rows` rows of a stick-slip series with period a_CG: F_fri a saw tooth, F_nor constant, the
/// bottom layer nearly at rest while sticking (10 m/s) and fast while slipping (900 m/s).
FrictionSeries stick_slip_series(std::size_t rows) {
    FrictionSeries s;
    for (std::size_t i = 0; i < rows; ++i) {
        s.sliding_m.push_back(static_cast<double>(i) * kDx);
        s.F_fri_N.push_back(tooth_N(i));
        s.F_nor_N.push_back(kFNor);
        s.cof.push_back(s.F_fri_N.back() / kFNor);
        s.bottom_vx_m_s.push_back(i % kPerPeriod < 90 ? 10.0 : 900.0);
    }
    return s;
}

AnalysisParams params() {
    return AnalysisParams{.a_cg_m = kACg};
}

double mean_of(const std::vector<double>& x, std::size_t begin, std::size_t end) {
    double sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) sum += x[i];
    return sum / static_cast<double>(end - begin);
}

TEST(FrictionAnalysis, StickSlipSawToothOfPeriodACg) {
    // 10.5 a_CG of sliding: window from row 100, 9 whole periods fit in its 9.5 a_CG.
    const FrictionSeries s = stick_slip_series(1051);
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);

    EXPECT_EQ(r.n_peaks, 9u);  // rows 190, 290, …, 990
    EXPECT_NEAR(r.stick_slip_period_m, kACg, 1e-9 * kACg);
    EXPECT_NEAR(r.stick_slip_period_spread_m, 0.0, 1e-9 * kACg);
    EXPECT_NEAR(r.period_over_a_cg, 1.0, 1e-9);
    EXPECT_NEAR(r.autocorr_period_m, kACg, 1e-3 * kACg);

    EXPECT_NEAR(r.window_start_m, kACg, 1e-12 * kACg);
    EXPECT_NEAR(r.window_end_m, 10.0 * kACg, 1e-9 * kACg);
    EXPECT_EQ(r.window_samples, 900u);  // rows [100, 1000)

    const double tooth_mean = mean_of(s.F_fri_N, 0, kPerPeriod);
    EXPECT_NEAR(r.mean_F_fri_N, tooth_mean, 1e-12 * tooth_mean);
    EXPECT_NEAR(r.mean_F_nor_N, kFNor, 1e-12 * kFNor);
    EXPECT_NEAR(r.mean_cof, tooth_mean / kFNor, 1e-12);
    EXPECT_NEAR(r.ratio_of_means_cof, tooth_mean / kFNor, 1e-12);
    EXPECT_NEAR(r.mean_abs_cof, tooth_mean / kFNor, 1e-12);
    EXPECT_NEAR(r.cof_amplitude, 0.1, 1e-12);
    EXPECT_NEAR(r.F_fri_amplitude_N, 1e-7, 1e-19);

    EXPECT_DOUBLE_EQ(r.bottom_vx_min_m_s, 10.0);
    EXPECT_DOUBLE_EQ(r.bottom_vx_max_m_s, 900.0);
    EXPECT_TRUE(r.stick_slip);
}

TEST(FrictionAnalysis, NoisyStickSlip) {
    FrictionSeries s = stick_slip_series(1051);
    std::mt19937 rng(2024);
    std::normal_distribution<double> noise(0.0, 1e-8);  // 5 % of the 2e-7 N peak-to-peak range
    for (double& f : s.F_fri_N) f += noise(rng);
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    EXPECT_EQ(r.n_peaks, 9u);
    EXPECT_NEAR(r.period_over_a_cg, 1.0, 0.03);
    EXPECT_NEAR(r.autocorr_period_m / kACg, 1.0, 0.02);
    EXPECT_NEAR(r.window_end_m - r.window_start_m, 9.0 * r.stick_slip_period_m, 1e-9 * kACg);
    EXPECT_TRUE(r.stick_slip);
}

TEST(FrictionAnalysis, WindowCutToWholePeriodsRemovesPartialPeriodBias) {
    const FrictionSeries s = stick_slip_series(1051);
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    // The uncut window (rows 100…1050) ends on half a rising tooth and has a lower mean.
    const double uncut = mean_of(s.F_fri_N, 100, 1051);
    const double whole = mean_of(s.F_fri_N, 0, kPerPeriod);
    ASSERT_GT(std::abs(uncut - whole), 1e-2 * whole);
    EXPECT_NEAR(r.mean_F_fri_N, whole, 1e-12 * whole);
}

TEST(FrictionAnalysis, SmoothModulationIsNotStickSlip) {
    FrictionSeries s;
    for (std::size_t i = 0; i < 1001; ++i) {
        const double phase = 2.0 * std::numbers::pi * static_cast<double>(i) / kPerPeriod;
        s.sliding_m.push_back(static_cast<double>(i) * kDx);
        s.F_fri_N.push_back(3e-7 + 1e-8 * std::sin(phase));
        s.F_nor_N.push_back(kFNor);
        s.cof.push_back(s.F_fri_N.back() / kFNor);
        s.bottom_vx_m_s.push_back(kV * (1.0 + 0.01 * std::sin(phase)));
    }
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    EXPECT_EQ(r.n_peaks, 9u);
    EXPECT_NEAR(r.stick_slip_period_m, kACg, 1e-3 * kACg);
    EXPECT_NEAR(r.bottom_vx_min_m_s, 0.99 * kV, 1e-3 * kV);
    EXPECT_FALSE(r.stick_slip);
    EXPECT_NEAR(r.mean_cof, 0.3, 1e-4);
    EXPECT_NEAR(r.cof_amplitude, 0.01, 1e-4);
}

TEST(FrictionAnalysis, IrregularLastRowIsHarmless) {
    FrictionSeries s = stick_slip_series(1051);
    const FrictionSummary regular = analyze_friction(s, {}, params(), kV);
    // A final short step (the run ended between output steps).
    s.sliding_m.push_back(s.sliding_m.back() + 0.3 * kDx);
    for (auto* c : {&s.F_fri_N, &s.F_nor_N, &s.cof, &s.bottom_vx_m_s}) c->push_back(c->back());
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    EXPECT_NEAR(r.autocorr_period_m, regular.autocorr_period_m, 1e-6 * kACg);
    EXPECT_NEAR(r.stick_slip_period_m, kACg, 1e-9 * kACg);
    EXPECT_EQ(r.window_samples, 900u);
}

TEST(FrictionAnalysis, ConstantSignalHasNoPeriod) {
    FrictionSeries s = stick_slip_series(1001);
    std::fill(s.F_fri_N.begin(), s.F_fri_N.end(), 3e-7);
    std::fill(s.cof.begin(), s.cof.end(), 0.3);
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    EXPECT_EQ(r.n_peaks, 0u);
    EXPECT_TRUE(std::isnan(r.stick_slip_period_m));
    EXPECT_TRUE(std::isnan(r.stick_slip_period_spread_m));
    EXPECT_TRUE(std::isnan(r.period_over_a_cg));
    EXPECT_TRUE(std::isnan(r.autocorr_period_m));
    EXPECT_FALSE(r.stick_slip);         // the velocity drops, but there is no periodic friction
    EXPECT_EQ(r.window_samples, 901u);  // uncut: rows 100 … 1000
    EXPECT_NEAR(r.window_end_m, 10.0 * kACg, 1e-12 * kACg);
    EXPECT_NEAR(r.mean_cof, 0.3, 1e-12);
    EXPECT_DOUBLE_EQ(r.cof_amplitude, 0.0);
}

TEST(FrictionAnalysis, EmptyAndShortSeriesGiveNaN) {
    const FrictionSummary empty = analyze_friction({}, {}, params(), kV);
    EXPECT_EQ(empty.window_samples, 0u);
    EXPECT_EQ(empty.n_peaks, 0u);
    EXPECT_TRUE(std::isnan(empty.mean_cof));
    EXPECT_TRUE(std::isnan(empty.window_end_m));
    EXPECT_TRUE(std::isnan(empty.stick_slip_period_m));
    EXPECT_TRUE(std::isnan(empty.energy_balance_error));
    EXPECT_FALSE(empty.stick_slip);

    // Half an a_CG of sliding ends before the default window starts.
    const FrictionSummary short_run = analyze_friction(stick_slip_series(50), {}, params(), kV);
    EXPECT_EQ(short_run.window_samples, 0u);
    EXPECT_DOUBLE_EQ(short_run.window_start_m, kACg);
    EXPECT_TRUE(std::isnan(short_run.mean_F_fri_N));
    EXPECT_TRUE(std::isnan(short_run.bottom_vx_min_m_s));
}

TEST(FrictionAnalysis, ExplicitStartAndMissingOrZeroColumns) {
    FrictionSeries s = stick_slip_series(1051);
    s.F_nor_N.clear();  // missing column
    const FrictionSummary r =
        analyze_friction(s, {}, AnalysisParams{.a_cg_m = kACg, .steady_start_m = 2.5 * kACg}, kV);
    EXPECT_NEAR(r.window_start_m, 2.5 * kACg, 1e-12 * kACg);
    EXPECT_EQ(r.window_samples, 800u);  // 8 whole periods from row 250
    EXPECT_TRUE(std::isnan(r.mean_F_nor_N));
    EXPECT_TRUE(std::isnan(r.ratio_of_means_cof));
    EXPECT_FALSE(std::isnan(r.mean_cof));

    s.F_nor_N.assign(s.sliding_m.size(), 0.0);  // zero normal force: no ratio, no crash
    EXPECT_TRUE(std::isnan(analyze_friction(s, {}, params(), kV).ratio_of_means_cof));
}

/// Cumulative energies over `rows` rows that balance exactly between first and last row
/// (with wiggles in between that must not matter).
EnergySeries balanced_energy(std::size_t rows) {
    EnergySeries e;
    for (std::size_t i = 0; i < rows; ++i) {
        const double t = static_cast<double>(i) / static_cast<double>(rows - 1);
        const double wiggle = 0.1 * std::sin(10.0 * std::numbers::pi * t);  // 0 at both ends
        e.kinetic_J.push_back(1.0 + 0.5 * t + wiggle);
        e.internal_J.push_back(0.3 * t);
        e.spring_J.push_back(2.0 + 0.6 * t - wiggle);
        e.work_drive_J.push_back(0.25 + 2.0 * t);
        e.work_dissipation_J.push_back(-0.5 * t);
        e.work_load_J.push_back(0.1 * t);
        e.work_interface_J.push_back(-0.2 * t);
        e.heat_viscosity_J.push_back(0.05 * t);
    }
    return e;  // ΔE = 0.5 + 0.3 + 0.6 = 1.4 = 2.0 − 0.5 + 0.1 − 0.2 = W
}

TEST(FrictionAnalysis, EnergyBalanceOnSyntheticColumns) {
    const FrictionSeries s = stick_slip_series(200);
    EnergySeries e = balanced_energy(200);
    FrictionSummary r = analyze_friction(s, e, params(), kV);
    EXPECT_NEAR(r.delta_kinetic_J, 0.5, 1e-12);
    EXPECT_NEAR(r.delta_internal_J, 0.3, 1e-12);
    EXPECT_NEAR(r.delta_spring_J, 0.6, 1e-12);
    EXPECT_NEAR(r.work_drive_J, 2.0, 1e-12);
    EXPECT_NEAR(r.work_dissipation_J, -0.5, 1e-12);
    EXPECT_NEAR(r.work_load_J, 0.1, 1e-12);
    EXPECT_NEAR(r.work_interface_J, -0.2, 1e-12);
    EXPECT_NEAR(r.heat_viscosity_J, 0.05, 1e-12);
    EXPECT_LT(r.energy_balance_error, 1e-12);

    // 0.02 J unaccounted for, relative to the largest term (W_drive = 2 J): error 0.01.
    e.internal_J.back() += 0.02;
    r = analyze_friction(s, e, params(), kV);
    EXPECT_NEAR(r.energy_balance_error, 0.01, 1e-12);

    // Heating is reported but not in the balance.
    e.internal_J.back() -= 0.02;
    e.heat_viscosity_J.back() += 1.0;
    EXPECT_LT(analyze_friction(s, e, params(), kV).energy_balance_error, 1e-12);

    // A missing term leaves the balance undefined; all-zero terms balance with error 0.
    e.work_load_J.clear();
    EXPECT_TRUE(std::isnan(analyze_friction(s, e, params(), kV).energy_balance_error));
    EnergySeries zero;
    for (auto* c : {&zero.kinetic_J, &zero.internal_J, &zero.spring_J, &zero.work_drive_J,
                    &zero.work_dissipation_J, &zero.work_load_J, &zero.work_interface_J}) {
        c->assign(3, 0.0);
    }
    EXPECT_DOUBLE_EQ(analyze_friction(s, zero, params(), kV).energy_balance_error, 0.0);
}

TEST(FrictionAnalysis, StickFractionIsTheShareOfTheWindowBelowHalfTheDriveVelocity) {
    // The bottom layer is at 10 m/s (< V/2) in 90 of every 100 rows and at 900 m/s in 10.
    FrictionSeries s = stick_slip_series(1051);
    EXPECT_DOUBLE_EQ(analyze_friction(s, {}, params(), kV).stick_fraction, 0.9);
    // Only the cut window counts: rows before it (one a_CG) and after it (half a period, all at
    // rest here) do not.
    for (std::size_t i = 0; i < 100; ++i) s.bottom_vx_m_s[i] = 900.0;
    for (std::size_t i = 1000; i < 1051; ++i) s.bottom_vx_m_s[i] = 0.0;
    EXPECT_DOUBLE_EQ(analyze_friction(s, {}, params(), kV).stick_fraction, 0.9);
    // Exactly V/2 is not below it; a faster drive makes all of the window stick.
    std::fill(s.bottom_vx_m_s.begin(), s.bottom_vx_m_s.end(), 0.5 * kV);
    EXPECT_DOUBLE_EQ(analyze_friction(s, {}, params(), kV).stick_fraction, 0.0);
    EXPECT_DOUBLE_EQ(analyze_friction(s, {}, params(), 2.0 * kV + 1e-9).stick_fraction, 1.0);
    s.bottom_vx_m_s.clear();
    EXPECT_TRUE(std::isnan(analyze_friction(s, {}, params(), kV).stick_fraction));
}

TEST(FrictionAnalysis, MeanCofIntervalFromBatchMeansOfPeriods) {
    // The CoF of each period of the window (rows 100 + 100 k …) is the tooth shifted by +d for
    // even k and −d for odd k: 20 period means base ± d, 10 of each. Anticorrelated, their
    // autocorrelation time is ½ (Sokal's window stops at lag 1): blocks of one period, 20 of
    // them; sample standard deviation d sqrt(20/19), standard error d / sqrt(19). (21.5 a_CG:
    // the window holds 20 whole periods of the measured period, a rounding above a_CG.)
    FrictionSeries s = stick_slip_series(2151);
    const double d = 0.01;
    for (std::size_t i = 100; i < s.cof.size(); ++i) s.cof[i] += ((i - 100) / 100) % 2 ? -d : d;
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    ASSERT_NEAR(r.stick_slip_period_m, kACg, 1e-9 * kACg);
    EXPECT_EQ(r.mean_cof_periods, 20u);
    EXPECT_EQ(r.blocks, 20u);
    EXPECT_NEAR(r.block_length_m, kACg, 1e-9 * kACg);
    EXPECT_NEAR(r.correlation_length_m, 0.5 * kACg, 1e-9 * kACg);
    EXPECT_NEAR(r.mean_cof_stderr, d / std::sqrt(19.0), 1e-12);
    EXPECT_NEAR(r.mean_cof_ci95, 2.093024054 * d / std::sqrt(19.0), 1e-8);
    EXPECT_NEAR(r.mean_cof, mean_of(s.cof, 100, 2100), 1e-15);

    // A regular tooth has the same mean in every period: a zero-width interval.
    const FrictionSummary regular = analyze_friction(stick_slip_series(2151), {}, params(), kV);
    EXPECT_NEAR(regular.mean_cof_ci95, 0.0, 1e-15);
    EXPECT_EQ(regular.blocks, 20u);
    // Nine periods are fewer than min_blocks = 10: no error bar, however regular the signal.
    const FrictionSummary nine = analyze_friction(stick_slip_series(1051), {}, params(), kV);
    EXPECT_EQ(nine.mean_cof_periods, 9u);
    EXPECT_EQ(nine.blocks, 9u);
    EXPECT_TRUE(std::isnan(nine.mean_cof_stderr));
    EXPECT_TRUE(std::isnan(nine.mean_cof_ci95));
    EXPECT_TRUE(std::isnan(nine.mean_F_fri_ci95_N));
    // Without a period the units are a_CG long.
    FrictionSeries flat = stick_slip_series(1001);
    std::fill(flat.F_fri_N.begin(), flat.F_fri_N.end(), 3e-7);
    const FrictionSummary no_period = analyze_friction(flat, {}, params(), kV);
    ASSERT_TRUE(std::isnan(no_period.stick_slip_period_m));
    EXPECT_EQ(no_period.mean_cof_periods, 9u);  // rows 100 … 1000: 9 whole a_CG
}

TEST(FrictionAnalysis, CorrelatedPeriodMeansGiveLongerBlocks) {
    // Period means that follow an AR(1) process (φ = 0.7, τ = ½ + φ/(1 − φ) = 2.8 periods)
    // over 400 periods: blocks of 1 + ceil(8 (τ − ½)) ≈ 20 periods, so fewer blocks than
    // periods, and an interval wider than the naive one from independent periods.
    FrictionSeries s = stick_slip_series(40151);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 0.01);
    double level = 0.0;
    for (std::size_t i = 100; i < s.cof.size(); ++i) {
        if ((i - 100) % 100 == 0) level = 0.7 * level + noise(rng);
        s.cof[i] += level;
    }
    const FrictionSummary r = analyze_friction(s, {}, params(), kV);
    ASSERT_EQ(r.mean_cof_periods, 400u);
    const double tau = r.correlation_length_m / kACg;
    EXPECT_GT(tau, 1.8);
    EXPECT_LT(tau, 5.0);
    EXPECT_NEAR(r.block_length_m / kACg, 1.0 + std::ceil(8.0 * (tau - 0.5) - 1e-9), 1e-6);
    EXPECT_EQ(r.blocks, static_cast<std::size_t>(400 / std::lround(r.block_length_m / kACg)));
    EXPECT_GE(r.blocks, 10u);
    // The naive error (period means as independent) is smaller than the batch means' by about
    // sqrt(2 τ) = 2.4.
    AnalysisParams naive = params();
    naive.block_correlation_times = 1e-12;  // blocks of one period
    const FrictionSummary n = analyze_friction(s, {}, naive, kV);
    EXPECT_EQ(n.blocks, 400u);
    EXPECT_GT(r.mean_cof_stderr, 1.6 * n.mean_cof_stderr);
}

TEST(FrictionAnalysis, MserWindowStartsAfterTheStartTransient) {
    // The CoF relaxes from +0.5 with a decay length of 5 a_CG onto the tooth, whose period
    // means scatter by 0.002: MSER puts the window's start where the excess has fallen to the
    // scatter's standard error (near 5 ln(0.5 / 2e-4) = 39 a_CG), well before half the 100.
    FrictionSeries s = stick_slip_series(10001);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> scatter(0.0, 0.002);
    double shift = 0.0;
    for (std::size_t i = 0; i < s.cof.size(); ++i) {
        if (i % kPerPeriod == 0) shift = scatter(rng);
        s.cof[i] += 0.5 * std::exp(-static_cast<double>(i) * kDx / (5.0 * kACg)) + shift;
    }
    AnalysisParams mser = params();
    mser.window_start = "mser";
    const FrictionSummary r = analyze_friction(s, {}, mser, kV);
    EXPECT_EQ(r.window_start_rule, "mser");
    EXPECT_GT(r.window_start_m, 10.0 * kACg);
    EXPECT_LT(r.window_start_m, 50.0 * kACg);
    const FrictionSummary one = analyze_friction(s, {}, params(), kV);
    EXPECT_EQ(one.window_start_rule, "one_a_cg");
    EXPECT_NEAR(one.window_start_m, kACg, 1e-9 * kACg);
    EXPECT_GT(one.mean_cof, r.mean_cof + 0.01);  // the transient biases the default window
    AnalysisParams fixed = params();
    fixed.window_start = "fixed";
    fixed.fixed_start_m = 42.0 * kACg;
    EXPECT_NEAR(analyze_friction(s, {}, fixed, kV).window_start_m, 42.0 * kACg, 1e-9 * kACg);
}

TEST(FrictionAnalysis, SteadyEnergyFailsWhileTheSystemStillStoresEnergy) {
    // 20 a_CG with the drive putting in 1e-15 J per a_CG: all of it lost at the interface
    // (steady), or half of it lost and half stored as spring energy (still storing).
    const FrictionSeries s = stick_slip_series(2001);
    auto energy = [&](double stored_share) {
        EnergySeries e;
        for (std::size_t i = 0; i < s.sliding_m.size(); ++i) {
            const double w = 1e-15 * s.sliding_m[i] / kACg;
            e.kinetic_J.push_back(1e-12);
            e.internal_J.push_back(0.0);
            e.spring_J.push_back(stored_share * w);
            e.work_drive_J.push_back(w);
            e.work_dissipation_J.push_back(0.0);
            e.work_load_J.push_back(0.0);
            e.work_interface_J.push_back(-(1.0 - stored_share) * w);
            e.heat_viscosity_J.push_back(0.0);
        }
        return e;
    };
    const FrictionSummary steady = analyze_friction(s, energy(0.0), params(), kV);
    EXPECT_TRUE(steady.steady_energy_known);
    EXPECT_TRUE(steady.steady_energy);
    EXPECT_NEAR(steady.stored_fraction, 0.0, 1e-9);
    EXPECT_NEAR(steady.interface_loss_per_a_cg_ci95_J, 0.0, 1e-24);
    const FrictionSummary storing = analyze_friction(s, energy(0.5), params(), kV);
    EXPECT_TRUE(storing.steady_energy_known);
    EXPECT_FALSE(storing.steady_energy);
    EXPECT_NEAR(storing.stored_fraction, 0.5, 1e-9);
    // Nothing flowing: undecided.
    const FrictionSummary idle = analyze_friction(s, {}, params(), kV);
    EXPECT_FALSE(idle.steady_energy_known);
    EXPECT_TRUE(to_json(idle)["steady_energy"].is_null());
}

TEST(FrictionAnalysis, EnergyPerACgSplitsTheDrivesWorkOverTheWindow) {
    // Per a_CG of sliding in the window: the drive puts in 5.0, the load 0.1; the interface takes
    // 2.0 and the dissipation 1.0; the viscous heat is 0.5 of E_int's rise of 0.8, and
    // E_kin + E_spring rise by 0.4 + 0.9, so 0.4 + 0.9 + 0.3 = 1.6 stays (×1e-15 J). Before the
    // window (a transient) every column jumps: it must not count.
    const FrictionSeries s = stick_slip_series(1051);
    EnergySeries e;
    for (const double x : s.sliding_m) {
        const double p = x / kACg, jump = x < kACg ? 0.0 : 7e-15;
        e.kinetic_J.push_back(1e-14 + 0.4e-15 * p + jump);
        e.internal_J.push_back(0.8e-15 * p + jump);
        e.spring_J.push_back(0.9e-15 * p - jump);
        e.work_drive_J.push_back(5e-15 * p + jump);
        e.work_dissipation_J.push_back(-1e-15 * p);
        e.work_load_J.push_back(0.1e-15 * p);
        e.work_interface_J.push_back(-2e-15 * p);
        e.heat_viscosity_J.push_back(0.5e-15 * p - 3.0 * jump);
    }
    const FrictionSummary r = analyze_friction(s, e, params(), kV);
    ASSERT_EQ(r.window_samples, 900u);  // rows [100, 1000): 9 a_CG
    const double tol = 1e-12 * 1e-15;
    EXPECT_NEAR(r.drive_work_per_a_cg_J, 5e-15, tol);
    EXPECT_NEAR(r.load_work_per_a_cg_J, 0.1e-15, tol);
    EXPECT_NEAR(r.interface_loss_per_a_cg_J, 2e-15, tol);
    EXPECT_NEAR(r.damping_loss_per_a_cg_J, 1e-15, tol);
    EXPECT_NEAR(r.viscous_heat_per_a_cg_J, 0.5e-15, tol);
    EXPECT_NEAR(r.stored_per_a_cg_J, 1.6e-15, tol);
    // The drive CoF: the drive's work per a_CG over a_CG <F_nor>, 5e-15 J / (1e-6 m 1e-6 N). Its
    // work per period is the same in every period: a zero-width interval from 9 blocks is none.
    EXPECT_NEAR(r.drive_cof, 5e-15 / (kACg * kFNor), 1e-12);
    EXPECT_TRUE(std::isnan(r.drive_cof_ci95));
    EXPECT_FALSE(r.F_nor_near_zero);
    EXPECT_DOUBLE_EQ(r.F_nor_min_N, kFNor);
    EXPECT_NEAR(r.drive_work_per_a_cg_J + r.load_work_per_a_cg_J,
                r.interface_loss_per_a_cg_J + r.damping_loss_per_a_cg_J +
                    r.viscous_heat_per_a_cg_J + r.stored_per_a_cg_J,
                tol);
    // Without the energy columns, or with no window, the split is undefined.
    EXPECT_TRUE(std::isnan(analyze_friction(s, {}, params(), kV).stored_per_a_cg_J));
    EXPECT_TRUE(
        std::isnan(analyze_friction(stick_slip_series(50), e, params(), kV).drive_work_per_a_cg_J));
}

TEST(FrictionAnalysis, JsonHasExactlyTheSummaryFieldsWithNullForNaN) {
    const FrictionSummary r = analyze_friction(stick_slip_series(1051), {}, params(), kV);
    const nlohmann::ordered_json j = to_json(r);
    const std::set<std::string> expected{"ratio_of_means_cof",
                                         "ratio_of_means_cof_ci95",
                                         "drive_cof",
                                         "drive_cof_ci95",
                                         "F_nor_near_zero",
                                         "F_nor_min_N",
                                         "window_start_m",
                                         "window_end_m",
                                         "window_samples",
                                         "mean_cof",
                                         "mean_abs_cof",
                                         "mean_F_fri_N",
                                         "mean_F_nor_N",
                                         "cof_amplitude",
                                         "F_fri_amplitude_N",
                                         "stick_slip_period_m",
                                         "stick_slip_period_spread_m",
                                         "n_peaks",
                                         "autocorr_period_m",
                                         "period_over_a_cg",
                                         "bottom_vx_min_m_s",
                                         "bottom_vx_max_m_s",
                                         "mean_contact_area_m2",
                                         "mean_contact_area_ci95_m2",
                                         "mean_contact_pressure_Pa",
                                         "mean_contact_pressure_ci95_Pa",
                                         "stick_slip",
                                         "delta_kinetic_J",
                                         "delta_internal_J",
                                         "delta_spring_J",
                                         "work_drive_J",
                                         "work_dissipation_J",
                                         "work_load_J",
                                         "work_interface_J",
                                         "heat_viscosity_J",
                                         "energy_balance_error",
                                         "stick_fraction",
                                         "window_start_rule",
                                         "mean_cof_stderr",
                                         "mean_cof_periods",
                                         "correlation_length_m",
                                         "block_length_m",
                                         "blocks",
                                         "mean_cof_ci95",
                                         "mean_F_fri_ci95_N",
                                         "interface_loss_per_a_cg_ci95_J",
                                         "damping_loss_per_a_cg_ci95_J",
                                         "viscous_heat_per_a_cg_ci95_J",
                                         "stored_per_a_cg_ci95_J",
                                         "stored_fraction",
                                         "steady_energy",
                                         "drive_work_per_a_cg_J",
                                         "load_work_per_a_cg_J",
                                         "interface_loss_per_a_cg_J",
                                         "damping_loss_per_a_cg_J",
                                         "viscous_heat_per_a_cg_J",
                                         "stored_per_a_cg_J"};
    ASSERT_TRUE(j.is_object());
    std::set<std::string> keys;
    for (const auto& [key, value] : j.items()) keys.insert(key);
    EXPECT_EQ(keys, expected);
    // The headline leads: the ratio of means and the drive CoF with their intervals.
    EXPECT_EQ(j.begin().key(), "ratio_of_means_cof");
    EXPECT_EQ(std::next(j.begin(), 2).key(), "drive_cof");

    EXPECT_EQ(j["window_samples"].get<std::size_t>(), 900u);
    EXPECT_EQ(j["n_peaks"].get<std::size_t>(), 9u);
    EXPECT_TRUE(j["stick_slip"].get<bool>());
    EXPECT_DOUBLE_EQ(j["mean_cof"].get<double>(), r.mean_cof);
    EXPECT_TRUE(j["energy_balance_error"].is_null());  // no energy series given: NaN
    EXPECT_TRUE(j["delta_kinetic_J"].is_null());
    EXPECT_EQ(nlohmann::ordered_json::parse(j.dump()), j);  // valid JSON text
}

}  // namespace
}  // namespace tribosph::analysis
