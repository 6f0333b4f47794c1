// `tribosph run` on a periodic track (model.periodic_x; tests/data/periodic-track-small.toml:
// 264 particles, a 6-cell slider on a 12-cell track): three track lengths of sliding with the
// energy budget closed and the stick-slip period of one a_CG; a checkpoint written before the
// slider's front crosses the end of the box restarts to the same series, row for row; layouts
// that contradict the track are bad input (exit 2, the key named, nothing written).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/csv_table.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

const fs::path kTrack = fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/periodic-track-small.toml";
constexpr double kTrackM = 10.26e-6, kACgM = 0.855e-6;

nlohmann::json summary_of(const fs::path& dir) {
    return nlohmann::json::parse(read_text(dir / "summary.json"));
}

TEST(PeriodicRun, ThreeTrackLengthsCloseTheEnergyBudgetWithAPeriodOfOneACg) {
    TempDir tmp;
    const fs::path out = tmp.work / "track";
    const Result r =
        run_tribosph("run " + quote(kTrack) + " --out " + quote(out) + " --quiet", tmp.io);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto s = summary_of(out);
    EXPECT_EQ(s["state"], "completed");
    EXPECT_EQ(s["layout_x"], "periodic_track_finite_slider");
    std::printf(
        "[ track ] %ld steps, energy_balance_error %.3e, period %.4f a_CG, mean |CoF| "
        "%.4f\n",
        s["steps"].get<long>(), s["energy_balance_error"].get<double>(),
        s["period_over_a_cg"].get<double>(), s["mean_abs_cof"].get<double>());
    EXPECT_LE(s["energy_balance_error"].get<double>(), 1e-5);
    EXPECT_NEAR(s["period_over_a_cg"].get<double>(), 1.0, 0.02);
    // The sliding distance runs on past three track lengths, continuous (no jump at a wrap).
    const auto table = io::read_csv_table(out / "timeseries.csv");
    const auto& sliding = table.column("sliding_m");
    const auto& vx = table.column("bottom_vx_m_s");
    ASSERT_GT(sliding.size(), 100u);
    EXPECT_GT(sliding.back(), 3.0 * kTrackM);
    double largest_step = 0, fastest = 0;
    for (std::size_t k = 1; k < sliding.size(); ++k) {
        largest_step = std::max(largest_step, sliding[k] - sliding[k - 1]);
        fastest = std::max(fastest, std::abs(vx[k]));
    }
    EXPECT_LT(largest_step, 0.1 * kACgM);
    EXPECT_LT(fastest, 1000.0);  // a jump of L_x in one step would read as 4e4 m/s
}

TEST(PeriodicRun, ACheckpointBeforeTheWrapRestartsToTheSameSeries) {
    TempDir tmp;
    const fs::path whole = tmp.work / "whole", split = tmp.work / "split";
    // The slider's front (6 a_CG from the start) reaches x = L_x after 6 a_CG of sliding, about
    // 250 steps: split at 100, continue to 400.
    const std::string settings = " --quiet --set run.snapshot_every=100 --set run.steps=";
    Result r = run_tribosph("run " + quote(kTrack) + " --out " + quote(whole) + settings + "400",
                            tmp.io, "whole");
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_tribosph("run " + quote(kTrack) + " --out " + quote(split) + settings + "100", tmp.io,
                     "first");
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_tribosph("run --restart " + quote(split) + " --quiet --set run.steps=400", tmp.io,
                     "rest");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(read_text(whole / "timeseries.csv"), read_text(split / "timeseries.csv"));
    EXPECT_EQ(read_text(whole / "snapshots/snapshots.xdmf"),
              read_text(split / "snapshots/snapshots.xdmf"));
    EXPECT_TRUE(Contains(read_text(whole / "snapshots/snapshots.xdmf"), "particles_unwrapped"));
    const auto sliding = io::read_csv_table(whole / "timeseries.csv").column("sliding_m");
    EXPECT_GT(sliding.back(), 7.0 * kACgM) << "the run should carry the slider across the wrap";
}

TEST(PeriodicRun, LayoutsThatContradictTheTrackAreBadInput) {
    struct Case {
        const char* what;
        std::string set;
        std::vector<std::string> must_contain;
    };
    const Case cases[] = {
        {"slider longer than the track",
         "--set model.slider_um=[11.115,3.42,2.565]",
         {"model.slider_um", "11.115", "longer than the substrate"}},
        {"track not a whole number of a_CG",
         "--set model.substrate_um=[10.6875,3.42,3.42]",
         {"model.n_l", "periodic track's length L_x"}},
        {"start beyond the track",
         "--set model.slider_x_offset_um=10.26",
         {"model.slider_x_offset_um", "10.26", "0 <= slider_x_offset_um < 10.26"}},
        {"slider edges meeting across the wrap",
         "--set model.slider_um=[8.55,3.42,2.565]",
         {"model.slider_um", "its own back edge"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        TempDir dir;
        const fs::path out = dir.work / "out";
        const Result r =
            run_tribosph("run " + quote(kTrack) + " --out " + quote(out) + " " + c.set, dir.io);
        EXPECT_EQ(r.status, 2) << r.err;
        for (const auto& part : c.must_contain) EXPECT_TRUE(Contains(r.err, part)) << r.err;
        EXPECT_FALSE(fs::exists(out)) << "--out was created";
        EXPECT_TRUE(listing(dir.work).empty());
    }
}

TEST(PeriodicRun, ModelSaysWhichLayoutTheSizesGive) {
    TempDir tmp;
    Result r = run_tribosph("model " + quote(kTrack), tmp.io, "finite");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "periodic track in x, finite slider with two edges")) << r.out;
    r = run_tribosph("model " + quote(kTrack) + " --set model.slider_um=[10.26,3.42,2.565]", tmp.io,
                     "periodic");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "periodic slider as long as it")) << r.out;
    r = run_tribosph("model " + quote(kReference16k), tmp.io, "paper");
    EXPECT_TRUE(Contains(r.out, "finite in x (the paper's layout")) << r.out;
}

}  // namespace
}  // namespace tribosph::e2e
