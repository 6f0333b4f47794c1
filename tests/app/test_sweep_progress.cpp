// The sweep's progress line (app/sweep_progress): the step read from the end of a running
// case's time series, and the text of the line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/sweep_progress.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::app {
namespace {

using e2e::TempDir;
using e2e::write_text;

TEST(SweepProgress, LastStepIsTheFirstColumnOfTheLastCompleteRow) {
    TempDir dir;
    const auto file = dir.work / "timeseries.csv";
    EXPECT_EQ(last_series_step(file), -1);  // not there yet
    write_text(file, "step,time_s,CoF\n");
    EXPECT_EQ(last_series_step(file), -1);  // the header only
    write_text(file, "step,time_s,CoF\n0,0,0.1\n1,4e-11,0.2\n");
    EXPECT_EQ(last_series_step(file), 1);
    write_text(file, "step,time_s,CoF\n0,0,0.1\n1,4e-11,0.2\n2,8e-1");  // row 2 being written
    EXPECT_EQ(last_series_step(file), 1);
    std::string many = "step,time_s,CoF\n";  // longer than the tail that is read
    for (int k = 0; k <= 5000; ++k) many += std::to_string(k) + ",1.2345678e-11,0.3141592\n";
    write_text(file, many);
    EXPECT_EQ(last_series_step(file), 5000);
}

TEST(SweepProgress, LineShowsEachRunningCaseWithStepShareAndEta) {
    const std::vector<CaseProgress> cases = {
        {2, 1200, 2355, 370.4}, {3, -1, 2355, -1}, {4, 10, 100, -1}, {5, 50, 100, 7300}};
    EXPECT_EQ(progress_text(cases, 15),
              "running: case 3/15 step 1200/2355 (51%) ETA 6 min 10 s; case 4/15 starting; case "
              "5/15 step 10/100 (10%); case 6/15 step 50/100 (50%) ETA 2 h 1 min");
}

}  // namespace
}  // namespace tribosph::app
