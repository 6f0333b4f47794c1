// Outputs that cannot be written (docs/checkpoints.md: What survives a failure). One chosen write
// fails with ENOSPC through the test hook TRIBOSPH_FAIL_WRITE (io/write_fault.hpp) — a time-series
// row, each part of a checkpoint, its rename, a snapshot, the XDMF index, the summary — or for
// real, past a file-size limit (RLIMIT_FSIZE: EFBIG, in HDF5's own writes). Each run ends with exit
// status 4, names the file and the system's reason, leaves no temporary file, keeps the last
// whole checkpoint, and `run --restart` from it (also past a row cut short) gives the time
// series (and snapshot index) of the run that never failed, row for row. A sweep stops starting
// cases after a case's exit status 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/checkpoint.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

// 24 steps, a checkpoint every 8 (at 8 and 16; the end's at 24) and a snapshot every 8.
const std::string kSettings =
    " --set run.steps=24 --set run.checkpoint_every=8 --set run.snapshot_every=8 "
    "--set run.threads=1 --quiet";

std::string run_args(const fs::path& dir) {
    return "run " + quote(kReference16k) + " --out " + quote(dir) + kSettings;
}

nlohmann::json read_json(const fs::path& p) {
    return nlohmann::json::parse(read_text(p));
}

/// The temporary files left in `dir` and below.
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& name : listing(dir))
        if (name.size() > 4 && name.substr(name.size() - 4) == ".tmp") found.push_back(name);
    return found;
}

struct Fault {
    const char* name;    ///< test name
    const char* plan;    ///< TRIBOSPH_FAIL_WRITE
    const char* file;    ///< the file the message names, in the run directory
    const char* what;    ///< what could not be done, as the message says it ({dir}: the run's)
    long stopped_after;  ///< the step after which the run stopped
    long checkpoint;     ///< the step of the checkpoint kept
};

std::ostream& operator<<(std::ostream& os, const Fault& f) {
    return os << f.plan;
}

class OutputFailure : public ::testing::TestWithParam<Fault> {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("output_failure_");
        const Result r = run_tribosph(run_args(dir_->root / "whole"), dir_->io, "whole");
        ASSERT_EQ(r.status, 0) << r.err;
    }
    static void TearDownTestSuite() { delete dir_; }
    static TempDir* dir_;
};

TempDir* OutputFailure::dir_ = nullptr;

TEST_P(OutputFailure, StopsWithStatus4AndTheLastCheckpointContinuesTheSameSeries) {
    const Fault& f = GetParam();
    const fs::path dir = dir_->root / f.name, whole = dir_->root / "whole";
    Result r = run_tribosph(run_args(dir), dir_->io, std::string(f.name) + "_failed",
                            std::string("TRIBOSPH_FAIL_WRITE='") + f.plan + "'");
    ASSERT_EQ(r.status, 4) << r.err;
    const std::string file = (dir / f.file).string();
    std::string what = f.what;
    if (const auto at = what.find("{dir}"); at != std::string::npos)
        what.replace(at, 5, dir.string());
    EXPECT_TRUE(
        Contains(r.err, "error: " + file + ": cannot " + what + ": No space left on device\n"));
    EXPECT_TRUE(Contains(r.err, "the run stopped after step " + std::to_string(f.stopped_after) +
                                    " of 24; the last whole checkpoint is " +
                                    (dir / "checkpoint.h5").string() + " (step " +
                                    std::to_string(f.checkpoint) + ")"));
    EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir)[0];
    EXPECT_EQ(io::read_checkpoint(dir / "checkpoint.h5").simulation.steps_done, f.checkpoint);
    if (std::string(f.file) != "summary.json.tmp") {
        EXPECT_TRUE(Contains(
            r.err, (dir / "summary.json").string() + " written (\"state\": \"output_failed\")"));
        const auto summary = read_json(dir / "summary.json");
        EXPECT_EQ(summary["state"], "output_failed");
        EXPECT_TRUE(Contains(summary["message"].get<std::string>(), file + ": cannot "));
        EXPECT_EQ(summary["steps"], f.stopped_after);
    }

    // As if a crash had cut a row short too: the restart drops it with the rows after the
    // checkpoint.
    std::ofstream(dir / "timeseries.csv", std::ios::app) << "25,2.5e-10,2.5e-";
    r = run_tribosph("run --restart " + quote(dir) + " --quiet", dir_->io,
                     std::string(f.name) + "_restarted");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(read_text(whole / "timeseries.csv"), read_text(dir / "timeseries.csv"));
    EXPECT_EQ(read_text(whole / "snapshots/snapshots.xdmf"),
              read_text(dir / "snapshots/snapshots.xdmf"));
    EXPECT_EQ(read_json(dir / "summary.json")["state"], "completed");
}

INSTANTIATE_TEST_SUITE_P(
    EachOutput, OutputFailure,
    ::testing::Values(
        // Rows: the header is write 1, the row of step k write k + 2.
        Fault{"row", "timeseries.csv:write#21", "timeseries.csv", "write the row of step 19", 19,
              16},
        // The second checkpoint (step 16), part by part.
        Fault{"create", "checkpoint.h5.tmp:create#2", "checkpoint.h5.tmp", "create the HDF5 file",
              16, 8},
        Fault{"group", "checkpoint.h5.tmp:/rates#2", "checkpoint.h5.tmp", "create group /rates", 16,
              8},
        Fault{"state", "checkpoint.h5.tmp:/state/x#2", "checkpoint.h5.tmp",
              "write dataset /state/x", 16, 8},
        Fault{"rates", "checkpoint.h5.tmp:/rates/du_visc#2", "checkpoint.h5.tmp",
              "write dataset /rates/du_visc", 16, 8},
        Fault{"tags", "checkpoint.h5.tmp:/tags/fixed#2", "checkpoint.h5.tmp",
              "write dataset /tags/fixed", 16, 8},
        Fault{"neighbors", "checkpoint.h5.tmp:/neighbors/z_build#2", "checkpoint.h5.tmp",
              "write dataset /neighbors/z_build", 16, 8},
        Fault{"ledger", "checkpoint.h5.tmp:/ledger@previous_power_viscosity#2", "checkpoint.h5.tmp",
              "write attribute previous_power_viscosity of /ledger", 16, 8},
        Fault{"checksum", "checkpoint.h5.tmp:/@checksum#2", "checkpoint.h5.tmp",
              "write attribute checksum of /", 16, 8},
        Fault{"close", "checkpoint.h5.tmp:close#2", "checkpoint.h5.tmp",
              "flush and close the HDF5 file", 16, 8},
        Fault{"fsync", "checkpoint.h5.tmp:fsync#2", "checkpoint.h5.tmp", "sync it to disk", 16, 8},
        Fault{"rename", "checkpoint.h5:rename#2", "checkpoint.h5",
              "replace it by {dir}/checkpoint.h5.tmp", 16, 8},
        // The snapshot of step 16 (before that step's checkpoint), and the index after it.
        Fault{"snapshot", "snapshot_000016.h5.tmp:velocity_m_s", "snapshots/snapshot_000016.h5.tmp",
              "write dataset velocity_m_s", 16, 8},
        Fault{"xdmf", "snapshots.xdmf.tmp:write#3", "snapshots/snapshots.xdmf.tmp", "write", 16, 8},
        // The summary at the end, after the last checkpoint.
        Fault{"summary", "summary.json.tmp:write", "summary.json.tmp", "write", 24, 24}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(OutputFailureAtStart, NoCheckpointAndTheSummarySaysItCannotBeWritten) {
    TempDir tmp;
    const fs::path dir = tmp.work / "run";
    const Result r =
        run_tribosph(run_args(dir), tmp.io, "failed", "TRIBOSPH_FAIL_WRITE=config.toml.tmp:write");
    ASSERT_EQ(r.status, 4) << r.err;
    EXPECT_TRUE(Contains(r.err, "error: " + (dir / "config.toml.tmp").string() +
                                    ": cannot write: No space left on device\nthe run stopped "
                                    "after step 0 of 24; no checkpoint was written"));
    EXPECT_TRUE(Contains(r.err, "summary.json could not be written either: "));
    EXPECT_EQ(listing(dir), std::set<std::string>{});
}

/// Past a file-size limit of 2 MB (RLIMIT_FSIZE; tribosph ignores SIGXFSZ) HDF5's own write of
/// a 4.7 MB checkpoint, or of a 2.6 MB snapshot, fails with EFBIG: the error is HDF5's, with the
/// system's reason from its error stack; no crash, no temporary left.
TEST(OutputFailureOfHdf5, AFileSizeLimitEndsTheRunWithStatus4) {
    TempDir tmp;
    for (const bool snapshots : {false, true}) {
        const fs::path dir = tmp.work / (snapshots ? "snapshots" : "checkpoint");
        const Result r =
            run_tribosph("run " + quote(kReference16k) + " --out " + quote(dir) +
                             " --quiet --set run.steps=12 --set run.checkpoint_every=8" +
                             (snapshots ? " --set run.snapshot_every=8" : ""),
                         tmp.io, dir.filename(), "prlimit --fsize=2000000");
        ASSERT_EQ(r.status, 4) << r.err;
        const std::string failed =
            snapshots ? (dir / "snapshots/snapshot_000000.h5.tmp").string() + ": cannot write "
                      : (dir / "checkpoint.h5.tmp").string() + ": cannot write dataset /";
        EXPECT_TRUE(Contains(r.err, "error: " + failed)) << r.err;
        EXPECT_TRUE(Contains(r.err, ": File too large\nthe run stopped after step " +
                                        std::string(snapshots ? "0" : "8") + " of 12"));
        EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir)[0];
        EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
        EXPECT_EQ(read_json(dir / "summary.json")["state"], "output_failed");
    }
}

/// A sweep whose first case cannot write its time series (the hook is inherited by every case)
/// starts no further case, keeps sweep.csv current and exits 4; run again once the fault is
/// gone, it runs every case.
TEST(OutputFailureOfASweep, StartsNoMoreCasesAndExits4) {
    TempDir tmp;
    const fs::path sweep = tmp.work / "sweep.toml", out = tmp.work / "out";
    write_text(sweep, "base = " + nlohmann::json(kReference16k.string()).dump() +
                          "\n[set]\n\"run.steps\" = 4\n\"run.threads\" = 1\n[grid]\n"
                          "\"load.normal_load_uN\" = [0.1, 0.2, 0.3]\n");
    const std::string args = "sweep " + quote(sweep) + " --out " + quote(out);
    Result r = run_tribosph(args, tmp.io, "failed", "TRIBOSPH_FAIL_WRITE=timeseries.csv:write#3");
    EXPECT_EQ(r.status, 4) << r.err;
    EXPECT_TRUE(Contains(r.err,
                         "case 1/3 done (output_failed) case-001_normal_load_uN=0.1: exit "
                         "status 4 (an output could not be written): error: " +
                             (out / "case-001_normal_load_uN=0.1/timeseries.csv").string() +
                             ": cannot write the row of step 1: No space left on device\n"));
    EXPECT_TRUE(Contains(r.err,
                         "sweep: an output could not be written; no more cases are "
                         "started"));
    EXPECT_TRUE(Contains(r.err, "1 output failed, 2 interrupted or not started"));
    EXPECT_FALSE(fs::exists(out / "case-002_normal_load_uN=0.2"));
    const std::string table = read_text(out / "sweep.csv");
    EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << table;
    EXPECT_TRUE(Contains(table, ",output_failed,")) << table;

    r = run_tribosph(args, tmp.io, "again");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_json(out / "case-003_normal_load_uN=0.3/summary.json")["state"], "completed");
}

}  // namespace
}  // namespace tribosph::e2e
