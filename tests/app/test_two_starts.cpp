// Two starts of one steady state (issue 38): a small periodic case that sticks
// (tests/data/periodic-stick-small.toml), started with the slider over the hollows of the
// substrate and 0.3 a_CG further along. Each start is an independent realisation of the same
// stick-slip; the 95 % intervals of the headline measures, the ratio of means and the drive CoF,
// must overlap, each from at least 10 blocks, while the normal force passes near zero (the flag
// set, the CoF signal's mean without an interval).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

const fs::path kStick = fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/periodic-stick-small.toml";

struct Interval {
    double value, half_width;
    bool overlaps(const Interval& o) const {
        return std::abs(value - o.value) <= half_width + o.half_width;
    }
};

TEST(TwoStarts, RatioOfMeansAndDriveCofIntervalsOverlapWhereTheSliderSticks) {
    TempDir tmp;
    std::vector<nlohmann::json> summaries;
    for (const char* offset : {"0.4275", "0.684"}) {
        const fs::path out = tmp.work / (std::string("start-") + offset);
        const Result r = run_tribosph("run " + quote(kStick) + " --out " + quote(out) +
                                          " --quiet --set model.slider_x_offset_um=" + offset,
                                      tmp.io, offset);
        ASSERT_EQ(r.status, 0) << r.err;
        summaries.push_back(nlohmann::json::parse(read_text(out / "summary.json")));
    }
    std::vector<Interval> ratio, drive;
    for (const auto& s : summaries) {
        std::printf(
            "[ two starts ] ratio of means %.4f ± %.4f, drive CoF %.4f ± %.4f, %zu blocks, stick "
            "fraction %.3f, F_nor min %.3e N\n",
            s["ratio_of_means_cof"].get<double>(), s["ratio_of_means_cof_ci95"].get<double>(),
            s["drive_cof"].get<double>(), s["drive_cof_ci95"].get<double>(),
            s["blocks"].get<std::size_t>(), s["stick_fraction"].get<double>(),
            s["F_nor_min_N"].get<double>());
        EXPECT_GT(s["stick_fraction"].get<double>(), 0.1);  // it sticks
        EXPECT_GE(s["blocks"].get<std::size_t>(), 10u);
        EXPECT_TRUE(s["F_nor_near_zero"].get<bool>());
        EXPECT_TRUE(s["mean_cof_ci95"].is_null());
        EXPECT_LE(s["energy_balance_error"].get<double>(), 1e-5);
        // The drive's work is resolved from zero: a friction, not noise about none.
        EXPECT_GT(s["drive_cof"].get<double>(), s["drive_cof_ci95"].get<double>());
        ratio.push_back(
            {s["ratio_of_means_cof"].get<double>(), s["ratio_of_means_cof_ci95"].get<double>()});
        drive.push_back({s["drive_cof"].get<double>(), s["drive_cof_ci95"].get<double>()});
    }
    EXPECT_TRUE(ratio[0].overlaps(ratio[1]));
    EXPECT_TRUE(drive[0].overlaps(drive[1]));
    // The two starts are different realisations, not the same run.
    EXPECT_NE(summaries[0]["ratio_of_means_cof"], summaries[1]["ratio_of_means_cof"]);
}

}  // namespace
}  // namespace tribosph::e2e
