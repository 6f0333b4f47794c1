// `mpirun -np N tribosph run` against the one-rank run of the reference case (200 steps, one
// thread per rank): every time-series column within 1e-10 of its largest magnitude (the
// per-particle fields agree to round-off on any number of ranks, tests/mpi; the global sums
// differ in rounding only), the same neighbour-list builds; a checkpoint written by 2 ranks
// continued on 3, one written by 3 ranks continued on 3 (bit-identical), 2 (as a 1 x 2 grid)
// and 1, and one of 1 rank rewritten on 3 and 2 with the same checksum and continued on 3; an
// output failure in each part of a checkpoint or a snapshot ends every rank with exit status 4
// and the checkpoint kept continues on another rank count; an unstable run keeps the one-rank
// run's last good state; a rank killed with SIGKILL leaves the last periodic checkpoint, which
// continues on 2 and on 3 ranks; run.precision = "mixed" on 2 ranks gives its one-rank series to
// 1e-7 of each column's scale. Skipped when tribosph is built without MPI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>

#include "io/checkpoint.hpp"
#include "io/csv_table.hpp"
#include "io/hdf5_file.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

#ifdef TRIBOSPH_MPIEXEC
/// `mpirun -np N tribosph ARGS`, allowed to run as root (CI); no leak check under the asan preset
/// (OpenMPI's plugins keep allocations until exit, see tests/CMakeLists.txt).
/// `env` (shell assignments) goes into the environment of mpirun and the ranks.
Result run_on_ranks(int ranks, const std::string& args, const fs::path& io, const std::string& tag,
                    const std::string& env = "") {
    return run_tribosph(args, io, tag,
                        env +
                            " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                            "ASAN_OPTIONS=detect_leaks=0 " +
                            quote(TRIBOSPH_MPIEXEC) + " --oversubscribe -np " +
                            std::to_string(ranks));
}

/// The process id of rank `rank` among the children of `launcher` (mpirun starts the ranks of
/// this machine itself), from /proc; -1 if there is none.
pid_t rank_pid(pid_t launcher, int rank) {
    const std::string mark = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    for (const auto& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::istringstream stat(read_text(entry.path() / "stat"));
        std::string pid, comm, state;
        long parent = 0;
        stat >> pid >> comm >> state >> parent;  // (tribosph's comm has no blanks)
        if (parent != launcher) continue;
        std::string environment = read_text(entry.path() / "environ");
        std::replace(environment.begin(), environment.end(), '\0', '\n');
        if (("\n" + environment).find("\n" + mark + "\n") != std::string::npos)
            return static_cast<pid_t>(std::stol(name));
    }
    return -1;
}

std::string run_args(const fs::path& dir, long steps) {
    return "run " + quote(kReference16k) + " --out " + quote(dir) +
           " --quiet --set run.threads=1 --set run.steps=" + std::to_string(steps);
}

TEST(MpiRun, TwoAndThreeRanksReproduceTheOneRankSeries) {
    TempDir tmp;
    const fs::path one = tmp.root / "np1";
    ASSERT_EQ(run_tribosph(run_args(one, 200), tmp.root / "io", "np1").status, 0);
    for (const int ranks : {2, 3}) {
        const fs::path dir = tmp.root / ("np" + std::to_string(ranks));
        const Result r = run_on_ranks(ranks, run_args(dir, 200), tmp.root / "io", dir.stem());
        ASSERT_EQ(r.status, 0) << r.err;
        expect_same_series(one / "timeseries.csv", dir / "timeseries.csv", 1e-10);
        const std::string summary = read_text(dir / "summary.json");
        EXPECT_TRUE(Contains(summary, "\"ranks\": " + std::to_string(ranks)));
        EXPECT_TRUE(Contains(summary, "\"neighbour_rebuilds\": 1"));
        EXPECT_TRUE(Contains(summary, "\"state\": \"completed\""));
        EXPECT_TRUE(fs::exists(dir / "checkpoint.h5"));
    }
}

TEST(MpiRun, MixedPrecisionOnTwoRanksGivesTheOneRankSeriesToSinglePrecision) {
    // run.precision = "mixed": a ghost cluster's origin is its first member on this rank, so a
    // boundary pair's float rounding differs from the one-rank run's; measured 6.6e-9 of the
    // scale (the viscous heat, E_int_J), 3.5e-9 for F_fri_spring_N, below for the rest.
    TempDir tmp;
    const std::string mixed = " --set 'run.precision=\"mixed\"'";
    const fs::path one = tmp.root / "np1", two = tmp.root / "np2";
    ASSERT_EQ(run_tribosph(run_args(one, 200) + mixed, tmp.root / "io", "np1").status, 0);
    const Result r = run_on_ranks(2, run_args(two, 200) + mixed, tmp.root / "io", "np2");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_series(one / "timeseries.csv", two / "timeseries.csv", 1e-7);
    EXPECT_TRUE(Contains(read_text(two / "summary.json"), "\"precision\": \"mixed\""));
}

TEST(MpiRun, APeriodicTrackOnTwoAndThreeRanksGivesTheOneRankSeries) {
    // 200 steps (4.8 um) of tests/data/periodic-track-small.toml with the slider's front at
    // x = L_x from the start: it crosses the wrap on every rank count; as x slabs on 2 and 3
    // ranks (the track's first and last slabs are neighbours) and as a 1 x 2 grid on 2 ranks.
    // The slider stays below x = 2^-16 m = 15.26 um: F_fri_spring_N = sum K (x0 + D - x), a
    // difference of positions, resolves its own scale (2e-12 N, 3e-11 m of spring) only to
    // K ulp(x) / 2e-12 N = 5e-11 per differing ulp, and ulp(x) doubles there (measured: 1.7e-10
    // after it, 1.4e-14 before; the finite layout's columns share this floor).
    TempDir tmp;
    const fs::path track = fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/periodic-track-small.toml";
    const auto args = [&](const fs::path& dir, const std::string& mode) {
        return "run " + quote(track) + " --out " + quote(dir) +
               " --quiet --set run.steps=200 --set model.slider_x_offset_um=5.13"
               " --set 'parallel.decomposition=\"" +
               mode + "\"'";
    };
    const fs::path one = tmp.root / "np1";
    ASSERT_EQ(run_tribosph(args(one, "slabs_x"), tmp.root / "io", "np1").status, 0);
    const auto reference = nlohmann::json::parse(read_text(one / "summary.json"));
    for (const auto& [ranks, mode] :
         {std::pair(2, "slabs_x"), std::pair(3, "slabs_x"), std::pair(2, "grid_xy")}) {
        const fs::path dir = tmp.root / ("np" + std::to_string(ranks) + mode);
        const Result r = run_on_ranks(ranks, args(dir, mode), tmp.root / "io", dir.stem());
        ASSERT_EQ(r.status, 0) << r.err;
        expect_same_series(one / "timeseries.csv", dir / "timeseries.csv", 1e-10);
        const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
        EXPECT_EQ(summary["ranks"], ranks);
        for (const char* key : {"mean_abs_cof", "mean_F_fri_N", "period_over_a_cg"})
            EXPECT_NEAR(summary[key].get<double>(), reference[key].get<double>(),
                        1e-9 * std::abs(reference[key].get<double>()))
                << key << " on " << ranks << " ranks, " << mode;
    }
}

TEST(MpiRun, ADissimilarTurnedPairOnTwoRanksGivesTheOneRankSeries) {
    // A Cu slider turned by 20 degrees on Fe (tests/data/dissimilar-turned-small.toml): its
    // carved particles are owned by position, its ghosts and interface partners found across the
    // ranks; as x slabs and as a 1 x 2 grid, and a two-rank checkpoint at step 100 continued on
    // one rank. Every column within 1e-10 of its scale but the five whose scale is a rounding
    // floor: F_fri_spring_N (sum K (x0 + D - x), a difference of positions: a few ulp of x are
    // 1e-9 of it) with the drive's and the dissipation's work, and E_int_J (7e-23 J, the linear
    // EOS leaves u at its start) with the viscous heat; measured 1.0e-9, 1.1e-10, 3.4e-10,
    // 3.0e-9 and 6.5e-10 (the slabs; the grid 1e-14).
    TempDir tmp;
    const fs::path config =
        fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/dissimilar-turned-small.toml";
    const std::map<std::string, double> floors = {{"F_fri_spring_N", 1e-8},
                                                  {"W_drive_J", 1e-8},
                                                  {"W_dissipation_J", 1e-8},
                                                  {"E_int_J", 1e-8},
                                                  {"Q_viscosity_J", 1e-8}};
    const auto args = [&](const fs::path& dir, const std::string& more) {
        return "run " + quote(config) + " --out " + quote(dir) + " --quiet" + more;
    };
    const fs::path one = tmp.root / "np1";
    ASSERT_EQ(run_tribosph(args(one, ""), tmp.root / "io", "np1").status, 0);
    for (const char* mode : {"slabs_x", "grid_xy"}) {
        const fs::path dir = tmp.root / mode;
        const Result r = run_on_ranks(
            2, args(dir, std::string(" --set 'parallel.decomposition=\"") + mode + "\"'"),
            tmp.root / "io", mode);
        ASSERT_EQ(r.status, 0) << r.err;
        expect_same_series(one / "timeseries.csv", dir / "timeseries.csv", 1e-10, floors);
    }
    const fs::path split = tmp.root / "split";
    ASSERT_EQ(run_on_ranks(2, args(split, " --set run.steps=100"), tmp.root / "io", "first").status,
              0);
    const Result rest = run_tribosph(
        "run --restart " + quote(split) + " --quiet --set run.steps=200", tmp.root / "io", "rest");
    ASSERT_EQ(rest.status, 0) << rest.err;
    expect_same_series(one / "timeseries.csv", split / "timeseries.csv", 1e-10, floors);
}

TEST(MpiRun, CheckpointOfTwoRanksContinuesOnThree) {
    TempDir tmp;
    const fs::path whole = tmp.root / "whole", split = tmp.root / "split";
    ASSERT_EQ(run_tribosph(run_args(whole, 60), tmp.root / "io", "whole").status, 0);
    const Result first = run_on_ranks(2, run_args(split, 30), tmp.root / "io", "first");
    ASSERT_EQ(first.status, 0) << first.err;
    const Result rest =
        run_on_ranks(3, "run --restart " + quote(split) + " --quiet --set run.steps=60",
                     tmp.root / "io", "rest");
    ASSERT_EQ(rest.status, 0) << rest.err;
    expect_same_series(whole / "timeseries.csv", split / "timeseries.csv", 1e-10);
}

TEST(MpiRun, CheckpointOfThreeRanksContinuesOnThreeTwoAndOne) {
    // Each rank reads only its own rows of the checkpoint: on the same rank count the
    // continuation is bit-identical, on others within the rounding of the global sums.
    TempDir tmp;
    const fs::path io = tmp.root / "io";
    const fs::path one = tmp.root / "one", three = tmp.root / "three", split = tmp.root / "split";
    ASSERT_EQ(run_tribosph(run_args(one, 60), io, "one").status, 0);
    Result r = run_on_ranks(3, run_args(three, 60), io, "three");
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_on_ranks(3, run_args(split, 30), io, "split");
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path on2 = tmp.root / "on2", on1 = tmp.root / "on1";
    fs::copy(split, on2, fs::copy_options::recursive);
    fs::copy(split, on1, fs::copy_options::recursive);
    const std::string rest = " --quiet --set run.steps=60";
    r = run_on_ranks(3, "run --restart " + quote(split) + rest, io, "on3");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(read_text(three / "timeseries.csv"), read_text(split / "timeseries.csv"));
    r = run_on_ranks(
        2, "run --restart " + quote(on2) + rest + " --set parallel.decomposition='\"grid_xy\"'", io,
        "on2");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_series(one / "timeseries.csv", on2 / "timeseries.csv", 1e-10);
    r = run_tribosph("run --restart " + quote(on1) + rest, io, "on1");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_series(one / "timeseries.csv", on1 / "timeseries.csv", 1e-10);
}

TEST(MpiRun, CheckpointOfOneRankContinuesOnThreeWithTheSameChecksum) {
    // Rewritten on 3 ranks (a restart with no step left) and on 2, the checkpoint of one rank
    // keeps its checksum: each dataset's is a sum over its rows, whoever writes them.
    TempDir tmp;
    const fs::path io = tmp.root / "io";
    const fs::path whole = tmp.root / "whole", one = tmp.root / "one";
    ASSERT_EQ(run_tribosph(run_args(whole, 60), io, "whole").status, 0);
    ASSERT_EQ(run_tribosph(run_args(one, 30), io, "one").status, 0);
    const auto checksum = [&] {
        return io::Hdf5File::open_read_only(one / "checkpoint.h5")
            .read_attribute<std::uint64_t>("/", "checksum");
    };
    const std::uint64_t written = checksum();
    for (const int ranks : {3, 2}) {
        const Result r = run_on_ranks(ranks, "run --restart " + quote(one) + " --quiet", io,
                                      "again" + std::to_string(ranks));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(checksum(), written) << ranks << " ranks";
    }
    const Result r =
        run_on_ranks(3, "run --restart " + quote(one) + " --quiet --set run.steps=60", io, "on3");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_series(whole / "timeseries.csv", one / "timeseries.csv", 1e-10);
}

/// An output that cannot be written (the test hook fails it on every rank) ends every rank with
/// exit status 4 (rank 0 MPI_Aborts with it after the summary), and the checkpoint kept
/// continues on other rank counts: a part of a checkpoint or snapshot (written by every rank
/// together, so failing on every rank), the sync and rename of a checkpoint (rank 0's).
struct RankFault {
    const char* name;    ///< test name
    int ranks;           ///< of the run that fails
    const char* plan;    ///< TRIBOSPH_FAIL_WRITE
    const char* file;    ///< the file the message names, in the run directory
    const char* what;    ///< what could not be done ({dir}: the run's)
    long stopped_after;  ///< the step after which the run stopped
    long checkpoint;     ///< the step of the checkpoint kept
};

std::ostream& operator<<(std::ostream& os, const RankFault& f) {
    return os << f.plan << " on " << f.ranks << " ranks";
}

class MpiOutputFailure : public ::testing::TestWithParam<RankFault> {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("mpi_output_failure_");
        const Result r = run_tribosph(failing_run(dir_->root / "whole"), dir_->io, "whole");
        ASSERT_EQ(r.status, 0) << r.err;
    }
    static void TearDownTestSuite() { delete dir_; }
    /// 24 steps with a checkpoint and a snapshot every 8.
    static std::string failing_run(const fs::path& dir) {
        return run_args(dir, 24) + " --set run.checkpoint_every=8 --set run.snapshot_every=8";
    }
    static TempDir* dir_;
};

TempDir* MpiOutputFailure::dir_ = nullptr;

TEST_P(MpiOutputFailure, EndsEveryRankWithStatus4AndTheCheckpointContinuesOnOtherRanks) {
    const RankFault& f = GetParam();
    const fs::path dir = dir_->root / f.name, whole = dir_->root / "whole";
    const Result r = run_on_ranks(f.ranks, failing_run(dir), dir_->io, std::string(f.name),
                                  std::string("TRIBOSPH_FAIL_WRITE='") + f.plan + "'");
    EXPECT_EQ(r.status, 4) << r.err;
    std::string what = f.what;
    if (const auto at = what.find("{dir}"); at != std::string::npos)
        what.replace(at, 5, dir.string());
    EXPECT_TRUE(Contains(r.err, "error: " + (dir / f.file).string() + ": cannot " + what +
                                    ": No space left on device\n"
                                    "the run stopped after step " +
                                    std::to_string(f.stopped_after) +
                                    " of 24; the last whole checkpoint is " +
                                    (dir / "checkpoint.h5").string() + " (step " +
                                    std::to_string(f.checkpoint) + ")"));
    // Said once, by rank 0 (OpenMPI's own notice of the abort says "errorcode 4").
    EXPECT_EQ(r.err.find("error: "), r.err.rfind("error: ")) << r.err;
    for (const auto& name : listing(dir)) EXPECT_FALSE(name.ends_with(".tmp")) << name;
    EXPECT_EQ(io::read_checkpoint(dir / "checkpoint.h5").simulation.steps_done, f.checkpoint);
    EXPECT_TRUE(Contains(read_text(dir / "summary.json"), "\"state\": \"output_failed\""));
    const int other = f.ranks == 3 ? 2 : 3;
    const Result rest = run_on_ranks(other, "run --restart " + quote(dir) + " --quiet", dir_->io,
                                     std::string(f.name) + "_rest");
    ASSERT_EQ(rest.status, 0) << rest.err;
    expect_same_series(whole / "timeseries.csv", dir / "timeseries.csv", 1e-10);
    EXPECT_EQ(read_text(whole / "snapshots/snapshots.xdmf"),
              read_text(dir / "snapshots/snapshots.xdmf"));
}

INSTANTIATE_TEST_SUITE_P(
    EachPart, MpiOutputFailure,
    ::testing::Values(RankFault{"dataset", 2, "checkpoint.h5.tmp:/state/x#2", "checkpoint.h5.tmp",
                                "write dataset /state/x", 16, 8},
                      RankFault{"create", 3, "checkpoint.h5.tmp:create#2", "checkpoint.h5.tmp",
                                "create the HDF5 file", 16, 8},
                      RankFault{"rates", 3, "checkpoint.h5.tmp:/rates/du_visc#2",
                                "checkpoint.h5.tmp", "write dataset /rates/du_visc", 16, 8},
                      RankFault{"ledger", 3, "checkpoint.h5.tmp:/ledger@previous_power_viscosity#2",
                                "checkpoint.h5.tmp",
                                "write attribute previous_power_viscosity of /ledger", 16, 8},
                      RankFault{"close", 3, "checkpoint.h5.tmp:close#2", "checkpoint.h5.tmp",
                                "flush and close the HDF5 file", 16, 8},
                      RankFault{"rename", 3, "checkpoint.h5:rename#2", "checkpoint.h5",
                                "replace it by {dir}/checkpoint.h5.tmp", 16, 8},
                      RankFault{"snapshot", 3, "snapshot_000016.h5.tmp:interface_force_N",
                                "snapshots/snapshot_000016.h5.tmp",
                                "write dataset interface_force_N", 16, 8}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(MpiRun, AnUnstableRunOnThreeRanksKeepsTheOneRanksLastGoodState) {
    // A density bound of 1 + 1e-10 is crossed at step 3; the last good state is written by
    // rank 0 from the ranks' rows a chunk at a time, by global id as on one rank.
    TempDir tmp;
    const std::string bound = " --set run.max_density_ratio=1.0000000001";
    const fs::path one = tmp.root / "one", three = tmp.root / "three";
    ASSERT_EQ(run_tribosph(run_args(one, 8) + bound, tmp.root / "io", "one").status, 3);
    const Result r = run_on_ranks(3, run_args(three, 8) + bound, tmp.root / "io", "three");
    ASSERT_EQ(r.status, 3) << r.err;
    const std::string state = read_text(one / "last_good_state.csv");
    EXPECT_EQ(count_lines(one / "last_good_state.csv"), 2 + 16000);
    EXPECT_EQ(read_text(three / "last_good_state.csv"), state);
    EXPECT_EQ(io::read_checkpoint(three / "checkpoint.h5").simulation.steps_done,
              io::read_checkpoint(one / "checkpoint.h5").simulation.steps_done);
}

/// A rank killed with SIGKILL (mpirun then ends the others) leaves the last periodic checkpoint
/// whole; the run continues from it on the same number of ranks and on another.
TEST(MpiRun, ARankKilledLeavesTheLastCheckpointToContinueOnAnyRankCount) {
    TempDir tmp;
    const fs::path whole = tmp.root / "whole", killed = tmp.root / "killed",
                   other = tmp.root / "other";
    constexpr long kSteps = 200;
    ASSERT_EQ(run_tribosph(run_args(whole, kSteps), tmp.root / "io", "whole").status, 0);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
    {
        Child mpirun({"run", kReference16k.string(), "--out", killed.string(), "--quiet", "--set",
                      "run.threads=1", "--set", "run.steps=" + std::to_string(kSteps), "--set",
                      "run.checkpoint_every=20"},
                     tmp.root / "io" / "killed.stderr",
                     {TRIBOSPH_MPIEXEC, "--oversubscribe", "-np", "2"});
        ASSERT_TRUE(mpirun.spawned());
        // The row of step 44 comes after the checkpoint of step 40.
        ASSERT_TRUE(wait_for_rows(mpirun, killed / "timeseries.csv", 45));
        const pid_t rank1 = rank_pid(mpirun.pid(), 1);
        ASSERT_GT(rank1, 0);
        ASSERT_EQ(::kill(rank1, SIGKILL), 0);
        EXPECT_NE(mpirun.wait(), 0);
    }
    const long step = io::read_checkpoint(killed / "checkpoint.h5").simulation.steps_done;
    EXPECT_GE(step, 40);
    EXPECT_LT(step, kSteps);
    EXPECT_EQ(step % 20, 0);
    fs::copy(killed, other, fs::copy_options::recursive);
    for (const auto& [dir, ranks] : {std::pair{killed, 2}, std::pair{other, 3}}) {
        const Result r = run_on_ranks(ranks, "run --restart " + quote(dir) + " --quiet",
                                      tmp.root / "io", dir.filename().string() + "_rest");
        ASSERT_EQ(r.status, 0) << r.err;
        expect_same_series(whole / "timeseries.csv", dir / "timeseries.csv", 1e-10);
    }
}

TEST(MpiRun, BadInputIsReportedOnceWithStatus2) {
    TempDir tmp;
    const Result r = run_on_ranks(
        2,
        "run " + quote(kReference16k) + " --out " + quote(tmp.root / "bad") + " --set sph.eta=-1",
        tmp.root / "io", "bad");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "error: --set sph.eta=-1:1: sph.eta = -1: must be a number > 0"));
    EXPECT_EQ(r.err.find("error"), r.err.rfind("error")) << r.err;  // said once
    EXPECT_FALSE(fs::exists(tmp.root / "bad"));
}
#else
TEST(MpiRun, BuiltWithoutMpi) {
    GTEST_SKIP() << "TRIBOSPH_ENABLE_MPI=OFF";
}
#endif

}  // namespace
}  // namespace tribosph::e2e
