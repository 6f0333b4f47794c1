// The energy-balance guard (run.max_energy_error): a scheme that amplifies its own waves slowly
// corrupts a run long before any bound on speed, displacement or density fires. Reproduced on a
// small system (the reference case at N_l = 6000: 2 000 particles) with the kick–drift–kick
// scheme at Courant number 0.3 on the longitudinal wave, where the perturbation grows by about
// 1.2 % per step (bench/stability/growth_map): without the guard 900 steps "complete" with
// exit 0 and an energy balance error near 1; with it the run stops, unstable, at step 563, its
// last good state saved. The staggered scheme at the same step is sound.
//
// And a sound run is not stopped: a stiff interface (k_x = 2000 K) under a slider started at
// rest, whose budget is still tiny at the first check, carries an offset from the first steps'
// quadrature of ~3e-3 of it: the guard measures the drift since its first check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/energy_ledger.hpp"
#include "io/csv_table.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

nlohmann::json read_json(const fs::path& p) {
    return nlohmann::json::parse(read_text(p));
}

const std::string kSmallFastGrowing =
    " --quiet --set model.n_l=6000 --set run.courant=0.3 --set run.steps=900 --set run.threads=1";

TEST(EnergyGuard, SilentCorruptionWithoutTheGuardIsReproduced) {
    const TempDir dir;
    const fs::path out = dir.work / "unguarded";
    const Result r =
        run_tribosph("run " + quote(kReference16k) + " --out " + quote(out) + kSmallFastGrowing +
                         " --set run.integrator='\"kdk\"' --set "
                         "run.max_energy_error=1e300",
                     dir.io);
    ASSERT_EQ(r.status, 0) << r.err;  // no other bound fires
    const auto s = read_json(out / "summary.json");
    EXPECT_EQ(s.at("state").get<std::string>(), "completed");
    EXPECT_GT(s.at("energy_balance_error").get<double>(), 0.1);
}

TEST(EnergyGuard, TheGuardStopsTheRunAsUnstableWithItsStateSaved) {
    const TempDir dir;
    const fs::path out = dir.work / "guarded";
    const Result r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(out) +
                                      kSmallFastGrowing + " --set run.integrator='\"kdk\"'",
                                  dir.io);
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(Contains(r.err, "energy balance error"));
    EXPECT_TRUE(Contains(r.err, "run.max_energy_error"));
    EXPECT_TRUE(Contains(r.err, "or run.integrator = \"staggered\""));  // the remedy for kdk
    const auto s = read_json(out / "summary.json");
    EXPECT_EQ(s.at("state").get<std::string>(), "unstable");
    EXPECT_TRUE(Contains(r.err, "since step 100"));  // the guard's first check
    EXPECT_LT(s.at("steps").get<long>(), 700);  // caught at step 563 (the drift since step 100)
    EXPECT_GT(s.at("steps").get<long>(), 100);
    EXPECT_TRUE(fs::is_regular_file(out / "checkpoint.h5"));
    EXPECT_TRUE(fs::is_regular_file(out / "last_good_state.csv"));
    // What the summary analyses stops at the last good step, long before the unguarded run's
    // error near 1 (4.2e-3 there: the whole balance, whose largest term swings).
    EXPECT_LT(s.at("energy_balance_error").get<double>(), 1e-2);
    EXPECT_TRUE(Contains(r.err, "the scheme creates energy"));  // its residual grows positive

    // The bound is not part of the trajectory: a restart may relax it and go on to the end.
    const Result on = run_tribosph(
        "run --restart " + quote(out) + " --quiet --set run.max_energy_error=1e300", dir.io, "on");
    ASSERT_EQ(on.status, 0) << on.err;
    EXPECT_EQ(read_json(out / "summary.json").at("state").get<std::string>(), "completed");
}

TEST(EnergyGuard, TheStaggeredSchemeAtTheSameStepCompletes) {
    const TempDir dir;
    const fs::path out = dir.work / "staggered";
    const Result r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(out) +
                                      kSmallFastGrowing + " --set run.integrator='\"staggered\"'",
                                  dir.io);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_LT(read_json(out / "summary.json").at("energy_balance_error").get<double>(), 1e-5);
}

/// The energy balance of row `row` of a time series, its stored energies counted from row 0.
analysis::EnergyBalance balance_at(const io::CsvTable& t, std::size_t row) {
    const auto change = [&](const char* name) { return t.column(name)[row] - t.column(name)[0]; };
    const auto value = [&](const char* name) { return t.column(name)[row]; };
    return analysis::energy_balance(change("E_kin_J"), change("E_int_J"), change("E_spring_J"),
                                    value("W_drive_J"), value("W_dissipation_J"), value("W_load_J"),
                                    value("W_interface_J"));
}

TEST(EnergyGuard, TheFirstStepsQuadratureOfAStiffInterfaceStartedAtRestIsNoInstability) {
    const TempDir dir;
    const fs::path out = dir.work / "stiff_at_rest";
    const Result r = run_tribosph(
        "run " + quote(kReference16k) + " --out " + quote(out) +
            " --quiet --set run.steps=150 --set run.output_every=1 --set run.threads=1"
            " --set interface.kx_over_K=2000.0 --set drive.velocity_m_s=10.0"
            " --set drive.slider_initial_velocity='\"rest\"' --set drive.ramp_ns=1968.83"
            " --set drive.slider_start_height='\"equilibrium\"'"
            " --set model.slider_x_offset_um=0.4275",
        dir.io);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_json(out / "summary.json").at("state").get<std::string>(), "completed");

    // The case the guard must not stop: at its first check (step 100 for the default bound)
    // the whole balance is off by more than the bound, from the first steps...
    const io::CsvTable t = io::read_csv_table(out / "timeseries.csv");
    ASSERT_EQ(t.column("step").size(), 151U);
    ASSERT_EQ(t.column("step")[100], 100.0);
    EXPECT_GT(balance_at(t, 100).error(), 1e-3);
    // ...and from then on its residual drifts by less than 0.6 of the bound (5.4e-4 measured).
    double scale_max = 0.0, drift_max = 0.0;
    for (std::size_t row = 1; row < 151; ++row) {
        const analysis::EnergyBalance b = balance_at(t, row);
        scale_max = std::max(scale_max, b.scale);
        if (row >= 100)
            drift_max =
                std::max(drift_max, std::abs(b.residual - balance_at(t, 100).residual) / scale_max);
    }
    EXPECT_LT(drift_max, 0.6e-3);
}

}  // namespace
}  // namespace tribosph::e2e
