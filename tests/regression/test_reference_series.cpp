// Regression: the first 200 steps of the 16 000-particle reference case against the time series
// stored in tests/data/reference-16k-200steps.csv, produced by commit 7fa5762 (before the pair
// loop was vectorised and std::exp replaced). Tolerance: 1e-6 of the column's largest magnitude
// (CoF crosses zero, so a pointwise relative error is not meaningful there).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/csv_table.hpp"

namespace {

TEST(ReferenceSeries, First200StepsOfTheReferenceCaseAreUnchanged) {
    const auto dir = std::filesystem::temp_directory_path() / "tribosph-regression-200";
    std::filesystem::remove_all(dir);
    const std::string cmd = std::string(TRIBOSPH_BINARY) + " run " + TRIBOSPH_SOURCE_DIR +
                            "/configs/paper/reference-16k.toml --out " + dir.string() +
                            " --quiet --set run.steps=200";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto now = tribosph::io::read_csv_table(dir / "timeseries.csv");
    const auto ref = tribosph::io::read_csv_table(std::filesystem::path(TRIBOSPH_SOURCE_DIR) /
                                                  "tests/data/reference-16k-200steps.csv");
    for (const char* name : {"time_s", "F_fri_N", "F_nor_N", "CoF", "F_fri_interface_N",
                             "F_nor_interface_N", "bottom_vx_m_s"}) {
        const auto& a = now.column(name);
        const auto& b = ref.column(name);
        ASSERT_EQ(a.size(), b.size()) << name;
        double scale = 0, worst = 0;
        for (double v : b) scale = std::max(scale, std::abs(v));
        for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
        EXPECT_LE(worst, 1e-6 * scale)
            << name << ": max deviation " << worst << " of scale " << scale;
        char dev[32];
        std::snprintf(dev, sizeof dev, "%.3e", worst / scale);
        RecordProperty(std::string(name) + "_max_rel_dev", dev);
        std::printf("[ regression ] %s: max deviation %s of the column's scale\n", name, dev);
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
