// `tribosph run --restart DIR` (docs/checkpoints.md): a run split at a step and
// continued from its checkpoint writes a time series bit-identical, row by row, to the run that
// never stopped; bad restarts (damaged, truncated, foreign or missing checkpoint, changed
// configuration, unreadable files) exit with status 2, name the file and touch nothing; an
// unstable run keeps its last good state as a checkpoint that can be continued.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph {
namespace {

using namespace e2e;

/// The split runs: the 16k reference with a Verlet skin so small that the list is rebuilt every
/// few steps (so its rebuild decisions and pair order must carry over the restart), and
/// snapshots every 10 steps.
const std::string kSplitSettings =
    " --set neighbors.skin_h=1e-8 --set run.snapshot_every=10 --quiet";
constexpr long kSteps = 30;

nlohmann::json read_json(const fs::path& p) {
    return nlohmann::json::parse(read_text(p));
}

class RestartSplit : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("restart_");
        whole_ = dir_->root / "whole";
        whole_result_ = new Result(
            run_tribosph("run " + quote(kReference16k) + " --out " + quote(whole_) +
                             " --set run.steps=" + std::to_string(kSteps) + kSplitSettings,
                         dir_->root / "io", "whole"));
    }
    static void TearDownTestSuite() {
        delete whole_result_;
        delete dir_;
    }
    void SetUp() override { ASSERT_EQ(whole_result_->status, 0) << whole_result_->err; }

    /// Runs the first `split` steps, continues with --restart to kSteps, compares with the whole
    /// run.
    void split_at(long split) {
        const fs::path run = dir_->root / ("split" + std::to_string(split));
        const fs::path io = dir_->root / "io";
        Result r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(run) +
                                    " --set run.steps=" + std::to_string(split) + kSplitSettings,
                                io, "first" + std::to_string(split));
        ASSERT_EQ(r.status, 0) << r.err;
        ASSERT_EQ(count_lines(run / "timeseries.csv"), split + 2);
        r = run_tribosph("run --restart " + quote(run) +
                             " --set run.steps=" + std::to_string(kSteps) + " --quiet",
                         io, "rest" + std::to_string(split));
        ASSERT_EQ(r.status, 0) << r.err;

        expect_same_rows(read_text(whole_ / "timeseries.csv"), read_text(run / "timeseries.csv"));
        EXPECT_EQ(read_text(whole_ / "snapshots/snapshots.xdmf"),
                  read_text(run / "snapshots/snapshots.xdmf"));
        const auto a = read_json(whole_ / "summary.json"), b = read_json(run / "summary.json");
        EXPECT_EQ(b["state"], "completed");
        EXPECT_EQ(b["steps"], kSteps);
        EXPECT_EQ(a["neighbour_rebuilds"], b["neighbour_rebuilds"]);
        EXPECT_GT(a["neighbour_rebuilds"].get<long>(), 2) << "the split should cross list rebuilds";
        EXPECT_EQ(a["mean_F_fri_N"], b["mean_F_fri_N"]);
        // the binary is named: the same one ran both parts and wrote the checkpoint
        const Result version = run_tribosph("--version", io, "version" + std::to_string(split));
        const std::string commit = a["tribosph_commit"].get<std::string>();
        EXPECT_FALSE(commit.empty());
        EXPECT_NE(version.out.find("(" + commit + ")"), std::string::npos) << version.out;
        EXPECT_TRUE(a["checkpoint_commit"].is_null());
        EXPECT_EQ(b["tribosph_commit"], commit);
        EXPECT_EQ(b["checkpoint_commit"], commit);
    }

    static TempDir* dir_;
    static fs::path whole_;
    static Result* whole_result_;
};

TempDir* RestartSplit::dir_ = nullptr;
fs::path RestartSplit::whole_;
Result* RestartSplit::whole_result_ = nullptr;

TEST_F(RestartSplit, AtStep11GivesBitIdenticalSeries) {
    split_at(11);
}
TEST_F(RestartSplit, AtStep23GivesBitIdenticalSeries) {
    split_at(23);
}

TEST(RestartRamp, ASplitInsideTheDrivesRampGivesBitIdenticalSeries) {
    // The start (a slider at rest at its equilibrium height, the drive ramped over 0.6 ns = 15
    // steps) is a function of the time and the configuration alone: split at step 7, inside the
    // ramp, the run continues as the one that never stopped.
    TempDir dir("restart_ramp_");
    const std::string start =
        " --set drive.slider_initial_velocity='\"rest\"' --set drive.ramp_ns=0.6"
        " --set drive.slider_start_height='\"equilibrium\"' --set interface.kx_over_K=200.0"
        " --quiet";
    const fs::path whole = dir.root / "whole", run = dir.root / "split", io = dir.root / "io";
    auto run_steps = [&](const fs::path& out, int steps) {
        return run_tribosph("run " + quote(kReference16k) + " --out " + quote(out) +
                                " --set run.steps=" + std::to_string(steps) + start,
                            io, out.filename().string());
    };
    Result r = run_steps(whole, 20);
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_steps(run, 7);
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_tribosph("run --restart " + quote(run) + " --set run.steps=20 --quiet", io, "rest");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(read_text(whole / "timeseries.csv"), read_text(run / "timeseries.csv"));
    EXPECT_EQ(read_json(whole / "summary.json")["start_travel_m"],
              read_json(run / "summary.json")["start_travel_m"]);
}

TEST(RestartDissimilar, ATurnedCuSliderOnFeContinuesBitIdentically) {
    // Per-body materials, levels and a turned lattice (tests/data/dissimilar-turned-small.toml):
    // split at step 90 of 200, the restart rebuilds both bodies from config.toml (which names
    // the materials) and continues as the run that never stopped; its energy budget closes.
    TempDir dir("restart_dissimilar_");
    const fs::path config =
        fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/dissimilar-turned-small.toml";
    const fs::path whole = dir.root / "whole", run = dir.root / "split", io = dir.root / "io";
    Result r =
        run_tribosph("run " + quote(config) + " --out " + quote(whole) + " --quiet", io, "whole");
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_tribosph(
        "run " + quote(config) + " --out " + quote(run) + " --quiet --set run.steps=90", io,
        "first");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(read_text(run / "config.toml").find("material                  = \"Cu\""),
              std::string::npos);
    r = run_tribosph("run --restart " + quote(run) + " --set run.steps=200 --quiet", io, "rest");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(read_text(whole / "timeseries.csv"), read_text(run / "timeseries.csv"));
    EXPECT_LE(read_json(whole / "summary.json")["energy_balance_error"].get<double>(), 1e-5);
}

// ---------------------------------------------------------------------------------------------
// Bad restarts: exit status 2, a message naming the file, nothing in the run directory touched.

class RestartBadInput : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("restart_bad_");
        run_ = dir_->root / "run";
        other_ = dir_->root / "other";
        const fs::path io = dir_->root / "io";
        status_ = run_tribosph("run " + quote(kReference16k) + " --out " + quote(run_) +
                                   " --set run.steps=10 --quiet",
                               io, "run")
                      .status;
        // A checkpoint of another model: N_l = 6000, 2000 particles.
        other_status_ =
            run_tribosph(
                "run " + quote(kReference16k) + " --out " + quote(other_) +
                    " --set model.n_l=6000 --set run.steps=2 --set run.snapshot_every=2 --quiet",
                io, "other")
                .status;
        pristine_ = new std::map<std::string, std::string>(contents(run_));
    }
    static void TearDownTestSuite() {
        delete pristine_;
        delete dir_;
    }
    void SetUp() override {
        ASSERT_EQ(status_, 0);
        ASSERT_EQ(other_status_, 0);
    }
    /// Puts the run directory back as it was after the run.
    void TearDown() override {
        for (const auto& e : fs::directory_iterator(run_)) fs::remove_all(e.path());
        for (const auto& [name, text] : *pristine_) {
            fs::create_directories((run_ / name).parent_path());
            write_text(run_ / name, text);
        }
    }

    /// `tribosph run --restart DIR ARGS` must exit with 2, say all of `must_contain` and leave
    /// every file of DIR as it was.
    void expect_refused(const std::string& args, const std::vector<std::string>& must_contain) {
        const auto before = contents(run_);
        const Result r =
            run_tribosph("run --restart " + quote(run_) + args + " --quiet", dir_->root / "io");
        EXPECT_EQ(r.status, 2) << r.err;
        for (const auto& part : must_contain) EXPECT_TRUE(Contains(r.err, part));
        EXPECT_TRUE(contents(run_) == before) << "the run directory was touched";
    }

    static fs::path checkpoint() { return run_ / "checkpoint.h5"; }

    static TempDir* dir_;
    static fs::path run_, other_;
    static int status_, other_status_;
    static std::map<std::string, std::string>* pristine_;
};

TempDir* RestartBadInput::dir_ = nullptr;
fs::path RestartBadInput::run_, RestartBadInput::other_;
int RestartBadInput::status_ = -1, RestartBadInput::other_status_ = -1;
std::map<std::string, std::string>* RestartBadInput::pristine_ = nullptr;

TEST_F(RestartBadInput, FlippedBytesAreDetected) {
    const std::string good = read_text(checkpoint());
    for (const double where : {0.25, 0.5, 0.75}) {
        std::string bad = good;
        const auto at = static_cast<std::size_t>(where * static_cast<double>(bad.size()));
        bad[at] = static_cast<char>(bad[at] ^ 0x5a);
        write_text(checkpoint(), bad);
        SCOPED_TRACE("byte " + std::to_string(at) + " of " + std::to_string(bad.size()));
        expect_refused("", {checkpoint().string(), "damaged"});
    }
}

TEST_F(RestartBadInput, TruncatedOrForeignFileIsRefused) {
    const std::string good = read_text(checkpoint());
    write_text(checkpoint(), good.substr(0, good.size() / 2));
    expect_refused("", {checkpoint().string()});
    write_text(checkpoint(), "not HDF5 at all\n");
    expect_refused("", {checkpoint().string()});
    fs::copy_file(other_ / "snapshots" / "snapshot_000000.h5", checkpoint(),
                  fs::copy_options::overwrite_existing);  // HDF5, but a snapshot
    expect_refused("", {checkpoint().string(), "not a tribosph checkpoint"});
}

TEST_F(RestartBadInput, MissingFilesAreNamed) {
    fs::remove(checkpoint());
    expect_refused("", {checkpoint().string()});
    write_text(checkpoint(), (*pristine_)["checkpoint.h5"]);
    fs::remove(run_ / "config.toml");
    expect_refused("", {(run_ / "config.toml").string()});
    write_text(run_ / "config.toml", (*pristine_)["config.toml"]);
    fs::remove(run_ / "timeseries.csv");
    expect_refused("", {(run_ / "timeseries.csv").string()});

    const Result r =
        run_tribosph("run --restart " + quote(dir_->root / "no_such_run"), dir_->root / "io");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "no_such_run"));
}

TEST_F(RestartBadInput, CheckpointOfAnotherModelIsRefused) {
    fs::copy_file(other_ / "checkpoint.h5", checkpoint(), fs::copy_options::overwrite_existing);
    expect_refused("", {checkpoint().string(), "2000 particles", "16000", "different model"});
}

TEST_F(RestartBadInput, ChangedConfigurationIsRefused) {
    expect_refused(" --set drive.K_N_m=0.06",
                   {checkpoint().string(), "drive.K_N_m", "0.051", "0.06"});
    const std::string config = read_text(run_ / "config.toml");
    write_text(run_ / "config.toml",
               std::regex_replace(config, std::regex("kx_over_K( *)= 0.2 "), "kx_over_K$1= 0.3 "));
    ASSERT_NE(read_text(run_ / "config.toml"), config);
    expect_refused("", {"interface.kx_over_K = 0.2 (checkpoint) vs 0.3"});
}

TEST_F(RestartBadInput, CheckpointBeyondTheRunLengthIsRefused) {
    expect_refused(" --set run.steps=5", {checkpoint().string(), "step 10", "run.steps"});
}

TEST_F(RestartBadInput, DamagedTimeSeriesIsRefused) {
    write_text(run_ / "timeseries.csv", "step,something_else\n0,1\n");
    expect_refused("", {(run_ / "timeseries.csv").string()});
}

TEST_F(RestartBadInput, RestartTakesNoConfigOrOut) {
    const Result r = run_tribosph("run " + quote(kReference16k) + " --restart " + quote(run_),
                                  dir_->root / "io");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contents(run_) == *pristine_);
}

// ---------------------------------------------------------------------------------------------

// A checkpoint that does not name the binary that wrote it (as before checkpoints did): the
// restart says so and records it, and continues.
TEST(RestartProvenance, ACheckpointOfAnUnnamedBinaryIsContinuedWithANote) {
    TempDir dir("restart_commit_");
    const fs::path run = dir.root / "run", io = dir.root / "io";
    Result r = run_tribosph(
        "run " + quote(kReference16k) + " --out " + quote(run) + " --set run.steps=5 --quiet", io,
        "first");
    ASSERT_EQ(r.status, 0) << r.err;
    {
        const hid_t file = H5Fopen((run / "checkpoint.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        EXPECT_GE(H5Adelete_by_name(file, "/", "tribosph_commit", H5P_DEFAULT), 0);
        H5Fclose(file);
    }
    r = run_tribosph("run --restart " + quote(run) + " --set run.steps=8", io, "rest");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("note: the checkpoint was written by tribosph unknown"), std::string::npos)
        << r.err;
    const auto s = read_json(run / "summary.json");
    EXPECT_EQ(s["checkpoint_commit"], "unknown");
    EXPECT_EQ(s["steps"], 8);
}

// A run directory of checkpoint format 4 (before the staggered step carried its start bracket),
// written by the binary of commit 4917f18 (tests/data/checkpoint-format-4: the 16k reference at
// N_l = 10 000, 432 particles, 10 steps): today's tribosph continues it, forming the start
// bracket in its first step's state pass as after a rewind, and gives the series of a run of
// today's binary that never stopped, to rounding: every column within 1e-9 of its scale
// (measured: 1.9e-10 at most, in the sums that cancel, F_nor_spring_N and E_int_J), the viscous
// heat, 5.9e-31 J here, within 1e-3 (measured 4.3e-4: the two binaries share its heat between
// neighbours differently, and it is 4.5e-4 apart before the restart already). A bracket taken
// as known, but zero, puts E_int_J off by 1.2e-2 of its scale.
TEST(RestartFormat, AVersion4CheckpointIsContinuedWithItsStartBracketFormedAnew) {
    TempDir dir("restart_v4_");
    const fs::path fixture = fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/checkpoint-format-4";
    const fs::path run = dir.root / "run", whole = dir.root / "whole", io = dir.root / "io";
    fs::copy(fixture, run);
    Result r = run_tribosph("run --restart " + quote(run) + " --set run.steps=20", io, "rest");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(Contains(r.err, "note: the checkpoint was written by tribosph 4917f187eb6d"));
    const auto s = read_json(run / "summary.json");
    EXPECT_EQ(s["steps"], 20);
    EXPECT_EQ(s["state"], "completed");
    EXPECT_EQ(s["checkpoint_commit"], "4917f187eb6d");
    r = run_tribosph("run " + quote(fixture / "config.toml") + " --out " + quote(whole) +
                         " --set run.steps=20 --quiet",
                     io, "whole");
    ASSERT_EQ(r.status, 0) << r.err;
    // The continued series keeps its own columns (an earlier tribosph's: no contact columns);
    // today's run writes those and the contact columns after them.
    const auto continued = io::read_csv_table(run / "timeseries.csv");
    ASSERT_EQ(continued.names.size(), 20u);
    EXPECT_EQ(continued.names.back(), "Q_viscosity_J");
    const auto today = io::read_csv_table(whole / "timeseries.csv");
    std::string text;
    for (std::size_t k = 0; k < continued.names.size(); ++k)
        text += (k ? "," : "") + today.names[k];
    for (std::size_t row = 0; row < today.columns[0].size(); ++row) {
        text += "\n";
        for (std::size_t k = 0; k < continued.names.size(); ++k)
            text += fmt::format("{}{:.17g}", k ? "," : "", today.columns[k][row]);
    }
    write_text(dir.root / "today.csv", text + "\n");
    expect_same_series(dir.root / "today.csv", run / "timeseries.csv", 1e-9,
                       {{"Q_viscosity_J", 1e-3}});
    // The continuation's checkpoint is of today's format, with the bracket known.
    const io::Checkpoint c = io::read_checkpoint(run / "checkpoint.h5");
    EXPECT_EQ(c.simulation.steps_done, 20);
    EXPECT_TRUE(c.simulation.start_bracket_known);
}

TEST(RestartUnstable, LastGoodStateIsCheckpointedAndCanBeContinued) {
    TempDir dir("restart_unstable_");
    const fs::path run = dir.root / "run";
    // A density bound of 1 + 1e-10 is crossed at step 3.
    Result r =
        run_tribosph("run " + quote(kReference16k) + " --out " + quote(run) +
                         " --set run.steps=8 --set run.max_density_ratio=1.0000000001 --quiet",
                     dir.root / "io", "unstable");
    ASSERT_EQ(r.status, 3) << r.err;
    const auto summary = read_json(run / "summary.json");
    EXPECT_EQ(summary["state"], "unstable");
    EXPECT_TRUE(fs::exists(run / "last_good_state.csv"));
    const io::Checkpoint c = io::read_checkpoint(run / "checkpoint.h5");
    EXPECT_EQ(c.simulation.steps_done, summary["steps"].get<long>());
    EXPECT_EQ(count_lines(run / "timeseries.csv"), c.simulation.steps_done + 2);

    // The bounds may change on restart: with the default bound the run goes on to the end.
    r = run_tribosph("run --restart " + quote(run) + " --set run.max_density_ratio=2.0 --quiet",
                     dir.root / "io");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_json(run / "summary.json")["state"], "completed");
    EXPECT_EQ(count_lines(run / "timeseries.csv"), 8 + 2);
    EXPECT_FALSE(fs::exists(run / "last_good_state.csv"));
}

}  // namespace
}  // namespace tribosph
