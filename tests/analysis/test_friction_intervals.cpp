// The headline friction measures and their intervals (summary.json's ratio_of_means_cof and
// drive_cof with their ci95) on synthetic records whose true values are known: a normal force
// that passes through zero (where the mean of the CoF signal (15) is carried by its spikes), an
// AR(1) saw tooth, and a stick-slip-like renewal process with random stick lengths. Each is drawn
// 200 times with its own seed (the first 1000 times: its coverage is the lowest, 92 %, from the
// batch means' bias with blocks of 1 + 8 (τ − ½) units at τ ≈ 1.2, about −14 % in the variance,
// and the scatter of τ's estimate; over 200 records the count's own standard deviation, 1.9 %,
// would decide); the 95 % intervals must hold the true value in at least 90 % of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/friction_analysis.hpp"

namespace tribosph::analysis {
namespace {

constexpr double kACg = 1e-6;  // a_CG [m]
constexpr double kV = 1.0;     // drive velocity [m/s]

/// A record from per-row F_fri, F_nor, the loss rate (the force the losses take, e.g. the
/// damping's), the energy the system holds (a spring's) and the lowest layer's velocity, with
/// `per_a_cg` rows per a_CG of sliding: the CoF is F_fri / F_nor, and the energy ledger closes as
/// in a run: the drive puts in what the losses take plus the change of what is held (W_drive =
/// Σ loss dx + held − held_0, W_dissipation = −Σ loss dx, E_kin = held, the other columns zero).
struct Record {
    FrictionSeries f;
    EnergySeries e;

    Record(const std::vector<double>& fri, const std::vector<double>& nor,
           const std::vector<double>& loss, const std::vector<double>& held,
           const std::vector<double>& vx, double per_a_cg) {
        const double dx = kACg / per_a_cg;
        double lost = 0.0;
        for (std::size_t i = 0; i < fri.size(); ++i) {
            f.sliding_m.push_back(static_cast<double>(i) * dx);
            f.F_fri_N.push_back(fri[i]);
            f.F_nor_N.push_back(nor[i]);
            f.cof.push_back(fri[i] / nor[i]);
            f.bottom_vx_m_s.push_back(vx[i]);
            if (i > 0) lost += loss[i] * dx;
            e.work_drive_J.push_back(lost + held[i] - held[0]);
            e.work_dissipation_J.push_back(-lost);
            e.kinetic_J.push_back(held[i]);
        }
        for (auto* column :
             {&e.internal_J, &e.spring_J, &e.work_load_J, &e.work_interface_J, &e.heat_viscosity_J})
            column->assign(fri.size(), 0.0);
    }
};

/// Counts, over records, how often each headline interval holds its true value.
struct Coverage {
    int ratio = 0, drive = 0, records = 0;

    void add(const FrictionSummary& r, double true_ratio, double true_drive) {
        ++records;
        ratio += std::abs(r.ratio_of_means_cof - true_ratio) <= r.ratio_of_means_cof_ci95;
        drive += std::abs(r.drive_cof - true_drive) <= r.drive_cof_ci95;
    }
    void expect_at_least(double fraction, const char* name) const {
        const double cr = double(ratio) / records, cd = double(drive) / records;
        std::printf("[ intervals ] %s: 95%% coverage of the ratio of means %.3f, drive CoF %.3f\n",
                    name, cr, cd);
        EXPECT_GE(cr, fraction) << name;
        EXPECT_GE(cd, fraction) << name;
        // Not the whole line either: the held energy's swing counted once, not once per block.
        EXPECT_LE(cd, 0.99) << name;
    }
};

/// One step of a stationary AR(1) process of unit variance: φ x + sqrt(1 − φ²) e.
double ar1_step(double x, double phi, std::normal_distribution<double>& e, std::mt19937_64& rng) {
    return phi * x + std::sqrt(1.0 - phi * phi) * e(rng);
}

TEST(FrictionIntervals, RatioCoversWhereTheNormalForcePassesThroughZero) {
    // F_nor = N0 (1 + 1.15 sin(2 pi x / a_CG)) plus a slow AR(1) level per a_CG and white noise:
    // it dips to −0.15 N0 once per a_CG, so the CoF signal F_fri / F_nor has poles. F_fri and the
    // losses' force oscillate about mu N0 and mu_d N0 and share F_nor's slow level (φ = 0.4 per
    // a_CG); a spring holds 2e-13 J (twice the losses' 9e-14 J per a_CG) that swings with a period
    // of 2.7 a_CG and a level of its own: the true ratio of means is mu, the true drive CoF mu_d.
    // 400 a_CG of window, 50 rows per a_CG.
    constexpr double n0 = 1e-7, mu = 0.6, mu_d = 0.9, per = 50.0;
    constexpr std::size_t rows = 401 * 50 + 1;
    Coverage coverage;
    for (int seed = 0; seed < 1000; ++seed) {
        std::mt19937_64 rng(1000 + seed);
        std::normal_distribution<double> e(0.0, 1.0);
        std::vector<double> fri(rows), nor(rows), loss(rows), held(rows), vx(rows, kV);
        double level = e(rng), own = e(rng), spring = e(rng);
        for (std::size_t i = 0; i < rows; ++i) {
            if (i % 50 == 0)
                level = ar1_step(level, 0.4, e, rng), own = ar1_step(own, 0.4, e, rng),
                spring = ar1_step(spring, 0.4, e, rng);
            const double phase = 2.0 * std::numbers::pi * double(i) / per;
            nor[i] = n0 * (1.0 + 1.15 * std::sin(phase) + 0.1 * level + 0.02 * e(rng));
            fri[i] = mu * n0 * (1.0 + 0.4 * std::cos(phase) + 0.1 * level + 0.05 * own) +
                     0.02 * n0 * e(rng);
            loss[i] =
                mu_d * n0 * (1.0 + 0.5 * std::sin(phase + 1.0) + 0.1 * own) + 0.02 * n0 * e(rng);
            held[i] = 2e-13 * (1.0 + 0.8 * std::sin(phase / 2.7) + 0.3 * spring);
        }
        const Record rec(fri, nor, loss, held, vx, per);
        const FrictionSummary r = analyze_friction(rec.f, rec.e, {.a_cg_m = kACg}, kV);
        ASSERT_TRUE(r.F_nor_near_zero) << seed;
        ASSERT_LT(r.F_nor_min_N, 0.0) << seed;
        ASSERT_TRUE(std::isnan(r.mean_cof_ci95)) << seed;  // the signal's mean gets no interval
        ASSERT_TRUE(std::isnan(r.mean_cof_stderr)) << seed;
        ASSERT_GE(r.blocks, 10u) << seed;
        coverage.add(r, mu, mu_d);
    }
    coverage.expect_at_least(0.90, "normal force through zero");
}

TEST(FrictionIntervals, RatioCoversAnAr1SawTooth) {
    // A saw tooth of period a_CG (F_fri rising from 1 to 3 over 90 % of it, falling over 10 %,
    // x 1e-7 N) plus a level per period that follows AR(1) with φ = 0.5 (τ = 1.5 periods); F_nor =
    // N0 with a level of the same process and its own; the losses take 1.2 F_fri, and a spring
    // charged along the tooth holds 1e-13 J (F_fri / 1e-7 N)². The true ratio is the tooth's mean
    // over N0, the drive CoF 1.2 times it. F_nor stays near N0: no flag.
    constexpr double n0 = 1e-6, per = 100.0;
    constexpr std::size_t rows = 401 * 100 + 1;
    const auto tooth = [](std::size_t i) {
        const double p = double(i % 100) / 100.0;
        return 1e-7 * (p < 0.9 ? 1.0 + 2.0 * p / 0.9 : 3.0 - 2.0 * (p - 0.9) / 0.1);
    };
    double tooth_mean = 0.0;
    for (std::size_t j = 0; j < 100; ++j) tooth_mean += tooth(j) / 100.0;
    Coverage coverage;
    for (int seed = 0; seed < 200; ++seed) {
        std::mt19937_64 rng(5000 + seed);
        std::normal_distribution<double> e(0.0, 1.0);
        std::vector<double> fri(rows), nor(rows), loss(rows), held(rows), vx(rows);
        double level = e(rng), own = e(rng);
        for (std::size_t i = 0; i < rows; ++i) {
            if (i % 100 == 0)
                level = ar1_step(level, 0.5, e, rng), own = ar1_step(own, 0.5, e, rng);
            fri[i] = tooth(i) + 2e-8 * level + 2e-9 * e(rng);
            nor[i] = n0 * (1.0 + 0.02 * level + 0.02 * own);
            loss[i] = 1.2 * fri[i];
            held[i] = 1e-13 * (fri[i] / 1e-7) * (fri[i] / 1e-7);
            vx[i] = i % 100 < 90 ? 0.05 * kV : 9.0 * kV;
        }
        const Record rec(fri, nor, loss, held, vx, per);
        const FrictionSummary r = analyze_friction(rec.f, rec.e, {.a_cg_m = kACg}, kV);
        ASSERT_FALSE(r.F_nor_near_zero) << seed;
        ASSERT_TRUE(std::isfinite(r.mean_cof_ci95)) << seed;
        ASSERT_GT(r.block_length_m, kACg) << seed;  // correlated periods: longer blocks
        ASSERT_GE(r.blocks, 10u) << seed;
        coverage.add(r, tooth_mean / n0, 1.2 * tooth_mean / n0);
    }
    coverage.expect_at_least(0.90, "AR(1) saw tooth");
}

TEST(FrictionIntervals, RatioCoversAnIntermittentStickSlip) {
    // A renewal process: sticks of L rows, L uniform in 8 … 38, in which F_fri rises from f0 at
    // r per row, then a slip of 3 rows in which F_fri kicks back to f0 − 1e-7 N and the contact
    // is nearly lost (F_nor = 0.02 N0: the flag is set). By the renewal-reward theorem the true
    // ratio of means is E[Σ F_fri] / E[Σ F_nor] over one cycle, and the drive CoF likewise with
    // the losses taking F_fri while it sticks and 0.2 f0 while it slips; a spring charged in the
    // stick holds up to 2e-13 J and lets go in the slip. 2 % white noise on each; about 400
    // cycles of about one a_CG (26 rows).
    constexpr double n0 = 1e-6, f0 = 0.5e-7, r = 8e-9, slip_fri = f0 - 1e-7, per = 25.0;
    constexpr int slip = 3, shortest = 8, longest = 38;
    constexpr std::size_t rows = 400 * 26;
    double sum_fri = 0.0, sum_nor = 0.0, sum_drive = 0.0;  // expected sums over one cycle
    for (int len = shortest; len <= longest; ++len) {
        const double l = len, ramp = l * f0 + r * l * (l - 1.0) / 2.0;
        sum_fri += ramp + slip * slip_fri;
        sum_nor += l * n0 + slip * 0.02 * n0;
        sum_drive += ramp + slip * 0.2 * f0;
    }
    Coverage coverage;
    for (int seed = 0; seed < 200; ++seed) {
        std::mt19937_64 rng(9000 + seed);
        std::normal_distribution<double> e(0.0, 1.0);
        std::uniform_int_distribution<int> stick_rows(shortest, longest);
        std::vector<double> fri, nor, loss, held, vx;
        while (fri.size() < rows) {
            const int len = stick_rows(rng);
            for (int j = 0; j < len + slip; ++j) {
                const bool sticks = j < len;
                const double f = sticks ? f0 + r * j : slip_fri;
                fri.push_back(f + 0.02 * f0 * e(rng));
                nor.push_back((sticks ? n0 : 0.02 * n0) + 0.02 * n0 * e(rng));
                loss.push_back((sticks ? f : 0.2 * f0) + 0.02 * f0 * e(rng));
                const double charge = sticks ? r * j / (r * longest) : 0.0;
                held.push_back(2e-13 * charge * charge);
                vx.push_back(sticks ? 0.05 * kV : 3.0 * kV);
            }
        }
        const Record rec(fri, nor, loss, held, vx, per);
        const FrictionSummary s = analyze_friction(rec.f, rec.e, {.a_cg_m = kACg}, kV);
        ASSERT_TRUE(s.F_nor_near_zero) << seed;
        ASSERT_GT(s.stick_fraction, 0.8) << seed;
        ASSERT_GE(s.blocks, 10u) << seed;
        coverage.add(s, sum_fri / sum_nor, sum_drive / sum_nor);
    }
    coverage.expect_at_least(0.90, "intermittent stick-slip");
}

}  // namespace
}  // namespace tribosph::analysis
