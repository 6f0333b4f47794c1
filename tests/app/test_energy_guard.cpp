// The energy-balance guard (run.max_energy_error): a scheme that amplifies its own waves slowly
// corrupts a run long before any bound on speed, displacement or density fires. Reproduced on a
// small system (the reference case at N_l = 6000: 2 000 particles) with the kick–drift–kick
// scheme at Courant number 0.3 on the longitudinal wave, where the perturbation grows by about
// 1.2 % per step (bench/stability/growth_map): without the guard 900 steps "complete" with
// exit 0 and an energy balance error near 1; with it the run stops, unstable, within a few
// hundred steps, its last good state saved. The staggered scheme at the same step is sound.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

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
    EXPECT_LT(s.at("steps").get<long>(), 600);
    EXPECT_GT(s.at("steps").get<long>(), 100);
    EXPECT_TRUE(fs::is_regular_file(out / "checkpoint.h5"));
    EXPECT_TRUE(fs::is_regular_file(out / "last_good_state.csv"));
    // What the summary analyses stops at the last good step, whose budget is within the bound.
    EXPECT_LT(s.at("energy_balance_error").get<double>(), 1e-3);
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

}  // namespace
}  // namespace tribosph::e2e
