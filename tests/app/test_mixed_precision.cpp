// run.precision = "mixed" (the SPH pair passes in single precision, sums and everything else in
// double) against "double" on whole runs: the reference case's measures within 1e-6 relative
// over its 354 steps and its budget closed to 1e-5 in each precision; a periodic track; a
// double checkpoint continued in mixed and back; a mixed run split by a restart bit-identical
// to the run that never stopped; `tribosph model` and summary.json name the precision.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

const std::string kMixed = " --set 'run.precision=\"mixed\"'";
const std::string kDouble = " --set 'run.precision=\"double\"'";

nlohmann::json summary_of(const fs::path& dir) {
    return nlohmann::json::parse(read_text(dir / "summary.json"));
}

/// Runs CONFIG into `dir` with `settings`, expecting a completed run.
void run_ok(const fs::path& config, const fs::path& dir, const std::string& settings,
            const fs::path& io) {
    const Result r =
        run_tribosph("run " + quote(config) + " --out " + quote(dir) + " --quiet" + settings, io,
                     dir.filename().string());
    ASSERT_EQ(r.status, 0) << r.err;
}

TEST(MixedPrecision, TheReferenceCaseGivesTheMeasuresOfDoubleToOneInAMillion) {
    // Measured (2026-12-25): mean |CoF|, CoF amplitude, period and <F_nor> within 4e-11; every
    // column of the series within 9e-7 of its scale (E_int_J, a rounding floor of 2e-19 J);
    // energy balance 1.15e-6 (double) and 3.5e-7 (mixed).
    TempDir tmp;
    const fs::path d = tmp.root / "double", m = tmp.root / "mixed";
    run_ok(kReference16k, d, "", tmp.io);
    run_ok(kReference16k, m, kMixed, tmp.io);
    const auto a = summary_of(d), b = summary_of(m);
    EXPECT_EQ(a["precision"], "double");
    EXPECT_EQ(b["precision"], "mixed");
    EXPECT_EQ(b["steps"], 354);
    for (const char* key :
         {"mean_abs_cof", "cof_amplitude", "stick_slip_period_m", "mean_F_nor_N"}) {
        const double x = a[key].get<double>(), y = b[key].get<double>();
        EXPECT_NEAR(y, x, 1e-6 * std::abs(x)) << key;
    }
    for (const auto& s : {a, b})
        EXPECT_LE(std::abs(s["energy_balance_error"].get<double>()), 1e-5) << s["precision"];
    expect_same_series(d / "timeseries.csv", m / "timeseries.csv", 1e-6,
                       {{"E_int_J", 2e-6}, {"Q_viscosity_J", 2e-6}});
}

TEST(MixedPrecision, APeriodicTrackGivesTheSeriesOfDoubleToSinglePrecision) {
    // tests/data/periodic-track-small.toml, 400 steps across the wrap: measured 4.0e-6 of its
    // scale for E_int_J (3.4e-21 J), 1.5e-6 for the viscous heat, 5e-8 and below for the rest.
    TempDir tmp;
    const fs::path track = fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/periodic-track-small.toml";
    const std::string steps = " --set run.steps=400";
    run_ok(track, tmp.root / "double", steps, tmp.io);
    run_ok(track, tmp.root / "mixed", steps + kMixed, tmp.io);
    expect_same_series(tmp.root / "double/timeseries.csv", tmp.root / "mixed/timeseries.csv", 1e-6,
                       {{"E_int_J", 1e-5}, {"Q_viscosity_J", 1e-5}});
    EXPECT_LE(std::abs(summary_of(tmp.root / "mixed")["energy_balance_error"].get<double>()), 1e-5);
}

TEST(MixedPrecision, ADoubleCheckpointContinuesInMixedAndBack) {
    // 20 steps in double, 20 in mixed, 20 in double against 60 in double: measured 1.1e-7 of
    // the scale (E_int_J) and 5.3e-8 (the springs' forces); the mixed part is named.
    TempDir tmp;
    const fs::path whole = tmp.root / "whole", split = tmp.root / "split";
    run_ok(kReference16k, whole, " --set run.steps=60", tmp.io);
    run_ok(kReference16k, split, " --set run.steps=20", tmp.io);
    for (const auto& [steps, precision] : {std::pair("40", kMixed), std::pair("60", kDouble)}) {
        const Result r = run_tribosph(
            "run --restart " + quote(split) + " --quiet --set run.steps=" + steps + precision,
            tmp.io, std::string("restart") + steps);
        ASSERT_EQ(r.status, 0) << r.err;
    }
    expect_same_series(whole / "timeseries.csv", split / "timeseries.csv", 1e-6);
    EXPECT_EQ(summary_of(split)["precision"], "double");
}

TEST(MixedPrecision, AMixedRunSplitByARestartIsBitIdentical) {
    TempDir tmp;
    const fs::path whole = tmp.root / "whole", split = tmp.root / "split";
    run_ok(kReference16k, whole, " --set run.steps=40" + kMixed, tmp.io);
    run_ok(kReference16k, split, " --set run.steps=20" + kMixed, tmp.io);
    const Result r = run_tribosph("run --restart " + quote(split) + " --quiet --set run.steps=40",
                                  tmp.io, "rest");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(read_text(whole / "timeseries.csv"), read_text(split / "timeseries.csv"));
    EXPECT_EQ(summary_of(split)["precision"], "mixed");
}

TEST(MixedPrecision, TheModelCommandNamesItAndRefusesAScaleSinglePrecisionCannotHold) {
    TempDir tmp;
    Result r = run_tribosph("model " + quote(kReference16k) + kMixed, tmp.io, "model");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "precision              mixed")) << r.out;
    // N_l = 100: h0 = 3.44e-8 m, where float's kernel gradients (h^-5) leave its range
    r = run_tribosph("model " + quote(kReference16k) + kMixed + " --set model.n_l=100", tmp.io,
                     "small");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "run.precision = \"mixed\"")) << r.err;
    EXPECT_TRUE(Contains(r.err, "3.44e-08 m")) << r.err;
    r = run_tribosph("model " + quote(kReference16k) + " --set 'run.precision=\"single\"'", tmp.io,
                     "bad");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "must be one of \"double\", \"mixed\"")) << r.err;
}

}  // namespace
}  // namespace tribosph::e2e
