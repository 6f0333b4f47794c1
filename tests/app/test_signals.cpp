// Signals (docs/checkpoints.md): SIGTERM/SIGINT finish the step, write a checkpoint,
// flush the outputs and exit with 143/130 and "state": "interrupted"; `--restart` then completes
// the run bit-identically to an uninterrupted one. A second signal ends the process at once.
// SIGKILL loses only the steps since the last periodic checkpoint. Each run is a child process.
#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph {
namespace {

using namespace e2e;

constexpr long kSteps = 40;
const std::string kStepsSet = "run.steps=" + std::to_string(kSteps);

/// `tribosph run CONFIG --out DIR --set ... --quiet` as a child process, stderr to `err`.
std::vector<std::string> run_args(const fs::path& out, const std::vector<std::string>& sets) {
    std::vector<std::string> args = {"run", kReference16k.string(), "--out", out.string(),
                                     "--quiet"};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    return args;
}

nlohmann::json read_json(const fs::path& p) {
    return nlohmann::json::parse(read_text(p));
}

class Signals : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { dir_ = new TempDir("signals_"); }
    static void TearDownTestSuite() { delete dir_; }

    fs::path run_dir(const std::string& name) const { return dir_->root / name; }
    fs::path err_file(const std::string& name) const {
        return dir_->root / "io" / (name + ".stderr");
    }

    /// The uninterrupted run, made on first use.
    static const fs::path& whole() {
        static const fs::path dir = dir_->root / "whole";
        if (!fs::exists(dir / "summary.json")) {
            const Result r =
                run_tribosph("run " + quote(kReference16k) + " --out " + quote(dir) +
                                 " --set run.steps=" + std::to_string(kSteps) + " --quiet",
                             dir_->root / "io", "whole");
            EXPECT_EQ(r.status, 0) << r.err;
        }
        return dir;
    }

    /// Continues `run` to the end and compares it with the uninterrupted run.
    void restart_and_compare(const fs::path& run) {
        const Result r =
            run_tribosph("run --restart " + quote(run) + " --quiet", dir_->root / "io", "restart");
        ASSERT_EQ(r.status, 0) << r.err;
        expect_same_rows(read_text(whole() / "timeseries.csv"), read_text(run / "timeseries.csv"));
        EXPECT_EQ(read_json(run / "summary.json")["state"], "completed");
    }

    static TempDir* dir_;
};

TempDir* Signals::dir_ = nullptr;

TEST_F(Signals, SigtermSavesStateAndRestartCompletesBitIdentically) {
    const fs::path run = run_dir("term");
    Child child(run_args(run, {kStepsSet}), err_file("term"));
    ASSERT_TRUE(child.spawned());
    ASSERT_TRUE(wait_for_rows(child, run / "timeseries.csv", 6))
        << "the run ended before it could be interrupted";
    child.signal(SIGTERM);
    ASSERT_EQ(child.wait(), 143) << read_text(err_file("term"));

    const auto summary = read_json(run / "summary.json");
    EXPECT_EQ(summary["state"], "interrupted");
    const long step = summary["steps"].get<long>();
    EXPECT_LT(step, kSteps);
    EXPECT_TRUE(Contains(summary["message"].get<std::string>(), "SIGTERM"));
    EXPECT_TRUE(Contains(read_text(err_file("term")), "--restart"));
    const io::Checkpoint c = io::read_checkpoint(run / "checkpoint.h5");
    EXPECT_EQ(c.simulation.steps_done, step);
    EXPECT_EQ(count_lines(run / "timeseries.csv"), step + 2);  // header, steps 0..step: flushed
    restart_and_compare(run);
}

TEST_F(Signals, SigintExitsWith130) {
    const fs::path run = run_dir("int");
    Child child(run_args(run, {kStepsSet}), err_file("int"));
    ASSERT_TRUE(child.spawned());
    ASSERT_TRUE(wait_for_rows(child, run / "timeseries.csv", 3));
    child.signal(SIGINT);
    ASSERT_EQ(child.wait(), 130) << read_text(err_file("int"));
    EXPECT_EQ(read_json(run / "summary.json")["state"], "interrupted");
    EXPECT_TRUE(fs::exists(run / "checkpoint.h5"));
}

TEST_F(Signals, SecondSignalExitsAtOnce) {
    const fs::path run = run_dir("twice");
    Child child(run_args(run, {kStepsSet}), err_file("twice"));
    ASSERT_TRUE(child.spawned());
    ASSERT_TRUE(wait_for_rows(child, run / "timeseries.csv", 3));
    child.signal(SIGTERM);  // two different signals, so they cannot merge into one
    child.signal(SIGINT);
    const int status = child.wait();
    EXPECT_TRUE(status == 130 || status == 143) << status;
    EXPECT_TRUE(Contains(read_text(err_file("twice")), "second signal"));
    EXPECT_FALSE(fs::exists(run / "summary.json"));  // written only at the end of a run
}

TEST_F(Signals, SigkillLosesOnlyTheStepsSinceTheLastCheckpoint) {
    const fs::path run = run_dir("kill");
    Child child(run_args(run, {kStepsSet, "run.checkpoint_every=10"}), err_file("kill"));
    ASSERT_TRUE(child.spawned());
    ASSERT_TRUE(wait_for_rows(child, run / "timeseries.csv", 26));
    child.signal(SIGKILL);
    ASSERT_EQ(child.wait(), -SIGKILL);

    const io::Checkpoint c = io::read_checkpoint(run / "checkpoint.h5");  // whole, never partial
    EXPECT_EQ(c.simulation.steps_done % 10, 0);
    EXPECT_GE(c.simulation.steps_done, 20);
    EXPECT_GT(count_lines(run / "timeseries.csv"), c.simulation.steps_done + 2);  // rows to drop
    restart_and_compare(run);
}

}  // namespace
}  // namespace tribosph
