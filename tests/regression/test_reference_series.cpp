// Regression: the first 200 steps of the 16 000-particle reference case against stored time
// series. Tolerances are fractions of each column's largest magnitude (CoF crosses zero, so a
// pointwise relative error is not meaningful there).
// - run.integrator = "kdk" at the former default dt (Courant number 0.1 on the shear wave =
//   0.1 sqrt(4/3) on the longitudinal one): tests/data/reference-16k-200steps.csv, produced by
//   commit 7fa5762 (before the pair loop was vectorised and std::exp replaced); 1e-6.
// - the default (run.integrator = "staggered", run.courant = 0.7):
//   tests/data/reference-16k-staggered-200steps.csv, produced by the commit that made C = 0.7
//   the default (the Newton-3 pair loop, AVX-512 clone; 1 and 2 threads gave the same bytes);
//   1e-9: room for another instruction set's fused multiply-adds and a pair loop that sums in
//   another order, far below any change of the physics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/csv_table.hpp"

namespace {

/// Runs the reference case for 200 steps with `overrides` and compares it with `stored`.
void expect_reference_series(const std::string& overrides, const char* stored, double tolerance) {
    // one directory per stored series and process: tests and worktrees run side by side
    const auto dir = std::filesystem::temp_directory_path() /
                     ("tribosph-regression-" + std::to_string(::getpid()) + "-" + stored);
    std::filesystem::remove_all(dir);
    const std::string cmd = std::string(TRIBOSPH_BINARY) + " run " + TRIBOSPH_SOURCE_DIR +
                            "/configs/paper/reference-16k.toml --out " + dir.string() +
                            " --quiet --set run.steps=200 " + overrides;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto now = tribosph::io::read_csv_table(dir / "timeseries.csv");
    const auto ref = tribosph::io::read_csv_table(std::filesystem::path(TRIBOSPH_SOURCE_DIR) /
                                                  "tests/data" / stored);
    for (const char* name : {"time_s", "F_fri_N", "F_nor_N", "CoF", "F_fri_interface_N",
                             "F_nor_interface_N", "bottom_vx_m_s"}) {
        const auto& a = now.column(name);
        const auto& b = ref.column(name);
        ASSERT_EQ(a.size(), b.size()) << name;
        double scale = 0, worst = 0;
        for (double v : b) scale = std::max(scale, std::abs(v));
        for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
        EXPECT_LE(worst, tolerance * scale)
            << name << ": max deviation " << worst << " of scale " << scale;
        char dev[32];
        std::snprintf(dev, sizeof dev, "%.3e", worst / scale);
        testing::Test::RecordProperty(std::string(name) + "_max_rel_dev", dev);
        std::printf("[ regression ] %s: max deviation %s of the column's scale\n", name, dev);
    }
    std::filesystem::remove_all(dir);
}

TEST(ReferenceSeries, TheDefaultStaggeredSchemeIsUnchanged) {
    expect_reference_series("", "reference-16k-staggered-200steps.csv", 1e-9);
}

TEST(ReferenceSeries, KickDriftKickAtTheFormerDefaultStepIsUnchanged) {
    expect_reference_series("--set run.integrator='\"kdk\"' --set run.courant=0.11547005383792516",
                            "reference-16k-200steps.csv", 1e-6);
}

}  // namespace
