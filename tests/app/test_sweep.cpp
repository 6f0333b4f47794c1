// `tribosph sweep`: expansion of sweep files (grid order, ties, [[case]] lists, directory names,
// errors naming the sweep file's line and key), the sweep.csv table, and end to end: a 2-case
// sweep that runs, resumes without re-running, re-runs an unfinished case, reports an unstable
// case with exit status 3 and rejects a bad key with exit status 2 before creating anything.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/sweep_spec.hpp"
#include "app/sweep_table.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

const fs::path kSource = TRIBOSPH_SOURCE_DIR;
/// A sweep file that is never written: next to the presets, so `base = "reference-16k.toml"`
/// resolves to configs/paper/reference-16k.toml.
const fs::path kVirtualSweep = kSource / "configs/paper/sweep.toml";

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

std::vector<std::string> names(const SweepSpec& spec) {
    std::vector<std::string> out;
    for (const auto& c : spec.cases) out.push_back(c.name);
    return out;
}

// ---------------------------------------------------------------------------------------------
// Expansion

TEST(SweepSpec, GridIsCartesianProductFirstKeyVaryingSlowest) {
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[set]
"run.sliding_um" = 17.1
[grid]
"interface.kz_over_kx" = [1.0, 0.5, 0.1]
"load.normal_load_uN" = [0.05, 0.2]
)",
                                       kVirtualSweep);
    EXPECT_EQ(spec.base, kSource / "configs/paper/reference-16k.toml");
    EXPECT_EQ(spec.swept_keys, (Strings{"interface.kz_over_kx", "load.normal_load_uN"}));
    EXPECT_EQ(names(spec),
              (std::vector<std::string>{"case-001_kz_over_kx=1.0_normal_load_uN=0.05",
                                        "case-002_kz_over_kx=1.0_normal_load_uN=0.2",
                                        "case-003_kz_over_kx=0.5_normal_load_uN=0.05",
                                        "case-004_kz_over_kx=0.5_normal_load_uN=0.2",
                                        "case-005_kz_over_kx=0.1_normal_load_uN=0.05",
                                        "case-006_kz_over_kx=0.1_normal_load_uN=0.2"}));
    EXPECT_EQ(spec.cases[3].index, 4u);
    EXPECT_EQ(spec.overrides(spec.cases[3]),
              (std::vector<std::string>{"run.sliding_um=17.1", "interface.kz_over_kx=0.5",
                                        "load.normal_load_uN=0.2"}));
    EXPECT_EQ(spec.cases[3].values[0].where, kVirtualSweep.string() + ":6");
}

TEST(SweepSpec, NestedTablesNameTheSameKeysInFileOrder) {
    // TOML tables are unordered maps; the expansion follows the file, not the alphabet.
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[grid.load]
normal_load_uN = [0.05, 0.2]
[grid.interface]
kz_over_kx = [1.0, 0.5]
)",
                                       kVirtualSweep);
    EXPECT_EQ(spec.swept_keys, (Strings{"load.normal_load_uN", "interface.kz_over_kx"}));
    EXPECT_EQ(spec.cases[1].name, "case-002_normal_load_uN=0.05_kz_over_kx=0.5");
}

TEST(SweepSpec, TieCopiesTheSweptValueAndStaysOutOfTheName) {
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[grid]
"interface.kz_over_kx" = [1.0, 0.1]
[tie]
"interface.ky_over_kx" = "interface.kz_over_kx"
)",
                                       kVirtualSweep);
    EXPECT_EQ(spec.swept_keys, (Strings{"interface.kz_over_kx", "interface.ky_over_kx"}));
    ASSERT_EQ(spec.cases.size(), 2u);
    EXPECT_EQ(spec.cases[1].name, "case-002_kz_over_kx=0.1");
    EXPECT_EQ(spec.overrides(spec.cases[1]),
              (std::vector<std::string>{"interface.kz_over_kx=0.1", "interface.ky_over_kx=0.1"}));
}

TEST(SweepSpec, CaseListTakesAnyTomlValueAndTheUnionOfKeys) {
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[[case]]
"interface.kx_over_K" = 1.0
[[case]]
"interface.kx_over_K" = 0.1
"run.dt_ps" = "auto"
[[case]]
"model.slider_um" = [17.1, 17.1, 8.55]
[[case]]
)",
                                       kVirtualSweep);
    EXPECT_EQ(spec.swept_keys,
              (std::vector<std::string>{"interface.kx_over_K", "run.dt_ps", "model.slider_um"}));
    EXPECT_EQ(names(spec), (std::vector<std::string>{
                               "case-001_kx_over_K=1.0", "case-002_kx_over_K=0.1_dt_ps=auto",
                               "case-003_slider_um=_17.1_17.1_8.55_", "case-004"}));
    EXPECT_EQ(spec.overrides(spec.cases[1]),
              (std::vector<std::string>{"interface.kx_over_K=0.1", "run.dt_ps=\"auto\""}));
    EXPECT_EQ(spec.overrides(spec.cases[2]),
              (std::vector<std::string>{"model.slider_um=[17.1, 17.1, 8.55]"}));
    EXPECT_TRUE(spec.overrides(spec.cases[3]).empty());
}

TEST(SweepSpec, CaseListCrossedWithTheGridListVaryingSlowest) {
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[[case]]
"drive.velocity_m_s" = 100.0
"run.sliding_um" = 30.0
[[case]]
"drive.velocity_m_s" = 1.0
[grid]
"interface.kz_over_kx" = [1.0, 0.1]
[tie]
"interface.ky_over_kx" = "interface.kz_over_kx"
)",
                                       kVirtualSweep);
    EXPECT_EQ(spec.swept_keys, (Strings{"drive.velocity_m_s", "run.sliding_um",
                                        "interface.kz_over_kx", "interface.ky_over_kx"}));
    EXPECT_EQ(names(spec), (Strings{"case-001_velocity_m_s=100.0_sliding_um=30.0_kz_over_kx=1.0",
                                    "case-002_velocity_m_s=100.0_sliding_um=30.0_kz_over_kx=0.1",
                                    "case-003_velocity_m_s=1.0_kz_over_kx=1.0",
                                    "case-004_velocity_m_s=1.0_kz_over_kx=0.1"}));
    EXPECT_EQ(spec.overrides(spec.cases[3]),
              (Strings{"drive.velocity_m_s=1.0", "interface.kz_over_kx=0.1",
                       "interface.ky_over_kx=0.1"}));
}

TEST(SweepSpec, DirectoryNamesAreSanitizedPaddedAndBounded) {
    const auto value = [](std::string key, std::string label) {
        return SweepAssignment{std::move(key), "", std::move(label), ""};
    };
    EXPECT_EQ(case_dir_name(7, 12, {value("sph.eos", "a/b c*:d"), value("run.x", "+1e-3")}),
              "case-007_eos=a_b_c_d_x=+1e-3");
    EXPECT_EQ(case_dir_name(7, 1000, {}), "case-0007");
    EXPECT_EQ(case_dir_name(1, 1, {value("run.x", std::string(400, 'z'))}).size(), 200u);
}

TEST(SweepSpec, BaseIsResolvedAgainstTheSweepFileInTheCopy) {
    const std::string text =
        "# my sweep\nbase = \"reference-16k.toml\"   # relative\n"
        "[grid]\n\"load.normal_load_uN\" = [0.05, 0.2]\n";
    const SweepSpec spec = parse_sweep(text, kVirtualSweep);
    EXPECT_TRUE(Contains(spec.resolved_toml, "# my sweep\n"));
    EXPECT_TRUE(Contains(spec.resolved_toml, spec.base.string()));
    EXPECT_FALSE(Contains(spec.resolved_toml, "# relative"));
    // The copy expands to the same cases from anywhere.
    const SweepSpec again = parse_sweep(spec.resolved_toml, "/somewhere/else/sweep.toml");
    EXPECT_EQ(again.base, spec.base);
    EXPECT_EQ(names(again), names(spec));
}

TEST(SweepSpec, BadSpecsNameFileLineAndKey) {
    const std::string grid = "[grid]\n\"load.normal_load_uN\" = [0.1]\n";
    const std::string tie = "[tie]\n\"interface.ky_over_kx\" = \"interface.kz_over_kx\"\n";
    const std::string base = "base = \"r.toml\"\n";
    const struct {
        const char* what;
        std::string toml;
        Strings must_contain;  ///< besides the file name
    } cases[] = {
        {"no base", grid, {"base"}},
        {"base not a string", "base = 3\n" + grid, {":1", "base"}},
        {"nothing swept", base, {"[grid]", "[[case]]"}},
        {"a key in both [grid] and [[case]]",
         base + grid + "[[case]]\n\"load.normal_load_uN\" = 0.2\n",
         {":3", "load.normal_load_uN", "[grid]", "[[case]]"}},
        {"grid value not an array",
         base + "[grid]\n\"load.normal_load_uN\" = 0.1\n",
         {":3", "load.normal_load_uN", "array"}},
        {"empty grid array",
         base + "[grid]\n\n\"load.normal_load_uN\" = []\n",
         {":4", "load.normal_load_uN", "non-empty"}},
        {"key without section",
         base + "[grid]\nnormal_load_uN = [0.1]\n",
         {":3", "normal_load_uN", "section.key"}},
        {"key given twice",
         base + grid + "load.normal_load_uN = [0.2]\n",
         {":4", "load.normal_load_uN", "twice"}},
        {"tie to an unswept key",
         base + grid + tie,
         {":5", "interface.ky_over_kx", "interface.kz_over_kx", "swept key"}},
        {"tied key also swept",
         base + "[grid]\n\"interface.kz_over_kx\" = [0.1]\n" +
             "\"interface.ky_over_kx\" = [0.1]\n" + tie,
         {":6", "interface.ky_over_kx"}},
        {"tie target missing in a case",
         base + "[[case]]\n\"interface.kz_over_kx\" = 0.1\n[[case]]\n" + tie,
         {":6", "case 2", "interface.kz_over_kx"}},
        {"set key also swept",
         base + "[set]\n\"load.normal_load_uN\" = 0.1\n" + grid,
         {":3", "load.normal_load_uN", "[set]"}},
        {"unknown top-level key", base + "bse = 1\n" + grid, {":2", "bse"}},
        {"case not a table list", base + "case = 1\n", {":2", "case"}},
        {"malformed TOML",
         base + "[grid]\n\"load.normal_load_uN\" = [0.1,,]\n",
         {":3", "malformed"}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.what);
        try {
            parse_sweep(c.toml, "dir/bad-sweep.toml");
            ADD_FAILURE() << "accepted";
        } catch (const config::ConfigError& e) {
            EXPECT_TRUE(Contains(e.what(), "dir/bad-sweep.toml"));
            for (const auto& part : c.must_contain) EXPECT_TRUE(Contains(e.what(), part));
        }
    }
}

TEST(SweepSpec, ValidationNamesTheSweepLineTheKeyAndTheCase) {
    const std::string base = "base = \"reference-16k.toml\"\n";
    const struct {
        const char* what;
        std::string toml;
        Strings must_contain;
    } cases[] = {
        {"unknown key",
         base + "[grid]\n\"load.normal_load_uN\" = [0.1]\n\"interface.kz_overkx\" = [0.1]\n",
         {"sweep.toml:4", "interface.kz_overkx", "interface.kz_over_kx", "case 1 of 1"}},
        {"bad value in the second case",
         base + "[grid]\n\"sph.eta\" = [1.2,\n  -1.0]\n",
         {"sweep.toml:4", "sph.eta", "-1", "case 2 of 2"}},
        {"bad [set] value",
         base + "[set]\n\"run.steps\" = 2.5\n[grid]\n\"load.normal_load_uN\" = [0.1]\n",
         {"sweep.toml:3", "run.steps", "2.5"}},
        {"geometry",
         base + "[grid]\n\"model.n_l\" = [3000, 1600]\n",
         {"sweep.toml:3", "model.n_l", "1600", "case 2 of 2"}},
        {"missing base",
         "base = \"no-such.toml\"\n[grid]\n\"load.normal_load_uN\" = [0.1]\n",
         {"sweep.toml:1", "no-such.toml"}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.what);
        const SweepSpec spec = parse_sweep(c.toml, kVirtualSweep);
        try {
            validate_sweep(spec);
            ADD_FAILURE() << "accepted";
        } catch (const config::ConfigError& e) {
            for (const auto& part : c.must_contain) EXPECT_TRUE(Contains(e.what(), part));
        }
    }
}

TEST(SweepSpec, ValidationReturnsEachCasesEffectiveConfiguration) {
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[set]
"run.dt_ps" = 100.0
[grid]
"load.normal_load_uN" = [0.05, 0.2]
)",
                                       kVirtualSweep);
    const auto configs = validate_sweep(spec);
    ASSERT_EQ(configs.size(), 2u);
    const auto second = config::parse_config(configs[1], "config.toml", {});
    EXPECT_DOUBLE_EQ(second.load.normal_load_uN, 0.2);
    EXPECT_DOUBLE_EQ(*second.run.dt_ps, 100.0);
}

// ---------------------------------------------------------------------------------------------
// sweep.csv

TEST(SweepTable, SweptKeysThenSortedScalarMeasuresWithEmptyCells) {
    const SweepSpec spec = parse_sweep(R"(
base = "reference-16k.toml"
[[case]]
"run.dt_ps" = "auto"
[[case]]
"model.slider_um" = [17.1, 17.1, 8.55]
[[case]]
)",
                                       kVirtualSweep);
    const std::vector<nlohmann::json> summaries = {
        {{"state", "completed"}, {"mean_cof", 0.25}, {"stick_slip", true}, {"peaks", {1, 2}}},
        {{"state", "unstable"}, {"mean_cof", nullptr}, {"message", "step 9, particle 2: \"bad\""}},
        nullptr};
    EXPECT_EQ(sweep_table_csv(spec, summaries),
              "case,dir,run.dt_ps,model.slider_um,mean_cof,message,state,stick_slip\n"
              "1,case-001_dt_ps=auto,auto,,0.25,,completed,true\n"
              "2,case-002_slider_um=_17.1_17.1_8.55_,,\"[17.1, 17.1, 8.55]\",,"
              "\"step 9, particle 2: \"\"bad\"\"\",unstable,\n"
              "3,case-003,,,,,,\n");
}

// ---------------------------------------------------------------------------------------------
// End to end

using e2e::Child;
using e2e::expect_same_rows;
using e2e::listing;
using e2e::quote;
using e2e::read_text;
using e2e::Result;
using e2e::run_tribosph;
using e2e::TempDir;
using e2e::wait_for_rows;
using e2e::write_text;

/// sweep.csv as rows of column name -> cell (RFC 4180 quoting).
std::vector<std::map<std::string, std::string>> read_table(const fs::path& file) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row(1);
    bool quoted = false;
    const std::string text = read_text(file);
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted && c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
            row.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (!quoted && c == ',') {
            row.emplace_back();
        } else if (!quoted && c == '\n') {
            rows.push_back(row);
            row.assign(1, "");
        } else {
            row.back() += c;
        }
    }
    std::vector<std::map<std::string, std::string>> out;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(rows[r].size(), rows[0].size()) << "row " << r;
        auto& m = out.emplace_back();
        for (std::size_t c = 0; c < rows[r].size() && c < rows[0].size(); ++c)
            m[rows[0][c]] = rows[r][c];
    }
    return out;
}

/// A sweep of `body` on a copy of the 16 000-particle reference case, next to the sweep file.
fs::path write_sweep(const TempDir& dir, const std::string& body) {
    fs::copy_file(kSource / "configs/paper/reference-16k.toml", dir.work / "reference-16k.toml");
    write_text(dir.work / "sweep.toml", "base = \"reference-16k.toml\"\n" + body);
    return dir.work / "sweep.toml";
}

/// Two loads, `steps` steps at a fast drive: 10 steps slide 1 um, past the one a_CG (0.855 um)
/// where the analysis window starts, so that the means are defined.
fs::path write_two_load_sweep(const TempDir& dir, int steps) {
    return write_sweep(dir, "[set]\n\"run.steps\" = " + std::to_string(steps) +
                                "\n\"run.threads\" = 1\n\"drive.velocity_m_s\" = 2500.0\n"
                                "[grid]\n\"load.normal_load_uN\" = [0.05, 0.2]\n");
}

TEST(SweepCli, CasesRunAtOnceShareTheCores) {
    // run.threads left at 0 and no OMP_NUM_THREADS: with --jobs 2 each case gets half the cores.
    TempDir dir;
    const fs::path sweep =
        write_sweep(dir,
                    "[set]\n\"run.steps\" = 10\n\"drive.velocity_m_s\" = 2500.0\n"
                    "[grid]\n\"load.normal_load_uN\" = [0.05, 0.2]\n");
    const fs::path out = dir.work / "out";
    const Result r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(out) + " --jobs 2",
                                  dir.io, "shared", "env -u OMP_NUM_THREADS");
    ASSERT_EQ(r.status, 0) << r.err;
    const long each = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()) / 2);
    EXPECT_TRUE(Contains(r.err, "OMP_NUM_THREADS=" + std::to_string(each) + " for each"));
    for (const char* c : {"case-001_normal_load_uN=0.05", "case-002_normal_load_uN=0.2"})
        EXPECT_EQ(nlohmann::json::parse(read_text(out / c / "summary.json")).at("threads"), each)
            << c;
    // One case at a time keeps all the cores.
    const Result one = run_tribosph("sweep " + quote(sweep) + " --out " + quote(dir.work / "one"),
                                    dir.io, "one", "env -u OMP_NUM_THREADS");
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_FALSE(Contains(one.err, "OMP_NUM_THREADS="));
}

TEST(SweepCli, RunsTwoCasesResumesAndRerunsAnUnfinishedOne) {
    TempDir dir;
    const fs::path sweep = write_two_load_sweep(dir, 10);
    const fs::path out = dir.work / "out";
    const std::string args = "sweep " + quote(sweep) + " --out " + quote(out) + " --jobs 2";
    const Result first = run_tribosph(args, dir.io);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_TRUE(Contains(first.err, "case 1/2 done (completed) case-001_normal_load_uN=0.05"));
    EXPECT_TRUE(Contains(first.err, "case 2/2 done (completed) case-002_normal_load_uN=0.2"));

    const fs::path case1 = out / "case-001_normal_load_uN=0.05";
    const fs::path case2 = out / "case-002_normal_load_uN=0.2";
    const double loads[] = {0.05, 0.2};
    for (const fs::path& c : {case1, case2}) {
        EXPECT_TRUE(fs::is_regular_file(c / "summary.json")) << c;
        EXPECT_TRUE(fs::is_regular_file(c / "run.log")) << c;
    }
    EXPECT_DOUBLE_EQ(config::load_config(case2 / "config.toml", {}).load.normal_load_uN, 0.2);
    const auto copy = parse_sweep(read_text(out / "sweep.toml"), out / "sweep.toml");
    EXPECT_EQ(copy.base, dir.work / "reference-16k.toml");

    const std::string table = read_text(out / "sweep.csv");
    const auto rows = read_table(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(rows[k].at("case"), std::to_string(k + 1));
        EXPECT_DOUBLE_EQ(std::stod(rows[k].at("load.normal_load_uN")), loads[k]);
        EXPECT_EQ(rows[k].at("state"), "completed");
        ASSERT_FALSE(rows[k].at("mean_F_nor_N").empty());
    }
    EXPECT_EQ(rows[0].at("dir"), case1.filename().string());
    EXPECT_NE(std::stod(rows[0].at("mean_F_nor_N")), std::stod(rows[1].at("mean_F_nor_N")));

    // Again: both cases are finished, nothing runs, the table is the same.
    const auto mtime1 = fs::last_write_time(case1 / "summary.json");
    const auto mtime2 = fs::last_write_time(case2 / "summary.json");
    const Result second = run_tribosph(args, dir.io);
    ASSERT_EQ(second.status, 0) << second.err;
    EXPECT_TRUE(Contains(second.err, "case 1/2 skipped (completed)"));
    EXPECT_TRUE(Contains(second.err, "case 2/2 skipped (completed)"));
    EXPECT_FALSE(Contains(second.err, "/2 started"));
    EXPECT_EQ(fs::last_write_time(case1 / "summary.json"), mtime1);
    EXPECT_EQ(fs::last_write_time(case2 / "summary.json"), mtime2);
    EXPECT_EQ(read_text(out / "sweep.csv"), table);

    // A case directory without a finished summary is run again (here: continued from the
    // checkpoint its run wrote at the end, which recomputes the same summary).
    fs::remove(case2 / "summary.json");
    const Result third = run_tribosph(args + " --quiet", dir.io);
    ASSERT_EQ(third.status, 0) << third.err;
    EXPECT_EQ(third.err, "");
    EXPECT_EQ(fs::last_write_time(case1 / "summary.json"), mtime1);
    ASSERT_TRUE(fs::is_regular_file(case2 / "summary.json"));
    const auto rerun = read_table(out / "sweep.csv");
    ASSERT_EQ(rerun.size(), 2u);
    EXPECT_EQ(rerun[1].at("mean_F_nor_N"), rows[1].at("mean_F_nor_N"));
}

TEST(SweepCli, InterruptedCaseResumesFromItsCheckpointAndTheTableStaysCurrent) {
    TempDir dir;
    const fs::path sweep = write_two_load_sweep(dir, 40);
    const std::string case2 = "case-002_normal_load_uN=0.2";
    const fs::path whole = dir.work / "whole", out = dir.work / "out";
    const Result straight = run_tribosph(
        "sweep " + quote(sweep) + " --out " + quote(whole) + " --quiet", dir.io, "whole");
    ASSERT_EQ(straight.status, 0) << straight.err;

    const fs::path err = dir.io / "interrupted.stderr";
    Child child({"sweep", sweep.string(), "--out", out.string()}, err);
    ASSERT_TRUE(child.spawned());
    ASSERT_TRUE(wait_for_rows(child, out / case2 / "timeseries.csv", 6))
        << "the sweep ended before its second case could be interrupted: " << read_text(err);
    // While case 2 runs, the table already has case 1.
    const auto during = read_table(out / "sweep.csv");
    ASSERT_EQ(during.size(), 2u);
    EXPECT_EQ(during[0].at("state"), "completed");
    EXPECT_EQ(during[1].at("state"), "");
    child.signal(SIGTERM);
    ASSERT_EQ(child.wait(), 143) << read_text(err);
    EXPECT_EQ(read_table(out / "sweep.csv")[1].at("state"), "interrupted");
    ASSERT_TRUE(fs::is_regular_file(out / case2 / "checkpoint.h5"));

    const Result again =
        run_tribosph("sweep " + quote(sweep) + " --out " + quote(out), dir.io, "again");
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(Contains(again.err, "case 1/2 skipped (completed)"));
    EXPECT_TRUE(Contains(again.err, "case 2/2 resumed from its checkpoint " + case2));
    // The continued case is the uninterrupted one, bit for bit; its log keeps both parts.
    expect_same_rows(read_text(whole / case2 / "timeseries.csv"),
                     read_text(out / case2 / "timeseries.csv"));
    EXPECT_TRUE(Contains(read_text(out / case2 / "run.log"), "--restart"));
    const auto rows = read_table(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].at("state"), "completed");
    EXPECT_EQ(rows[1].at("mean_F_nor_N"), read_table(whole / "sweep.csv")[1].at("mean_F_nor_N"));
}

TEST(SweepCli, TwoStartsTabulateTheStickSlipFields) {
    // The slider started at V and at rest (the drive ramped over 0.2 ns, 5 steps of 40 ps: at
    // 2500 m/s the automatic step would cover a third of an a_CG) at 2500 m/s:
    // 3 um of travel after the start, so a window of more than two a_CG. Started at V the
    // lowest layer never drops below V/2; started at rest it cannot reach V/2 (its springs
    // stretch by at most 3.3 um: K 3.3 um / M_CG = 3.4e7 m/s^2 for 1.4 ns, 0.05 m/s).
    TempDir dir;
    const fs::path sweep = write_sweep(dir, R"(
[set]
"run.sliding_um" = 3.0
"run.threads" = 1
"run.dt_ps" = 40.0
"drive.velocity_m_s" = 2500.0
"drive.ramp_ns" = 0.2
[grid]
"drive.slider_initial_velocity" = ["drive", "rest"]
)");
    const fs::path out = dir.work / "out";
    const Result r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(out), dir.io);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = read_table(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 2u);
    const auto value = [&](std::size_t k, const char* key) {
        const std::string& cell = rows[k].at(key);
        EXPECT_FALSE(cell.empty()) << key << " of case " << k + 1;
        return cell.empty() ? NAN : std::stod(cell);
    };
    const double a_cg = 0.855e-6, travel_in_ramp = 0.5 * 2500.0 * 0.2e-9;
    EXPECT_EQ(value(0, "start_travel_m"), 0.0);
    EXPECT_NEAR(value(1, "start_travel_m"), travel_in_ramp, 1e-12 * travel_in_ramp);
    EXPECT_EQ(value(0, "stick_fraction"), 0.0);
    EXPECT_EQ(value(1, "stick_fraction"), 1.0);
    EXPECT_LT(value(1, "bottom_vx_max_m_s"), 1.0);
    for (std::size_t k = 0; k < 2; ++k) {
        SCOPED_TRACE("case " + std::to_string(k + 1));
        // The window starts one a_CG after the start, and takes two periods (a_CG: the regular
        // modulation at V; no period at rest, so blocks of a_CG).
        EXPECT_GE(value(k, "window_start_m"), value(k, "start_travel_m") + a_cg - 1e-12);
        // Two periods are fewer than analysis.min_blocks = 10: no standard error, no interval
        // (empty cells), whatever the two values.
        EXPECT_EQ(value(k, "mean_cof_periods"), 2.0);
        EXPECT_EQ(rows[k].at("mean_cof_stderr"), "");
        EXPECT_EQ(rows[k].at("mean_cof_ci95"), "");
        EXPECT_EQ(rows[k].at("interface_loss_per_a_cg_ci95_J"), "");
        EXPECT_LE(value(k, "blocks"), 2.0);
        EXPECT_EQ(rows[k].at("window_start_rule"), "one_a_cg");
        const double in = value(k, "drive_work_per_a_cg_J") + value(k, "load_work_per_a_cg_J");
        const double out_ = value(k, "interface_loss_per_a_cg_J") +
                            value(k, "damping_loss_per_a_cg_J") +
                            value(k, "viscous_heat_per_a_cg_J") + value(k, "stored_per_a_cg_J");
        // To the rounding of the energies, 1e-16 of the slider's kinetic energy at V (1e-19 J:
        // started at V nothing changes but round-off).
        const double kinetic = 0.5 * 4000 * 5.00757e-15 * 2500.0 * 2500.0;
        EXPECT_NEAR(in, out_, 1e-3 * std::max(std::abs(in), std::abs(out_)) + 1e-15 * kinetic);
    }
    // At rest the drive's work goes into the stretching springs: all of it stays, and the
    // steady-state check of the budget fails.
    EXPECT_GT(value(1, "drive_work_per_a_cg_J"), 0.0);
    EXPECT_NEAR(value(1, "stored_per_a_cg_J"), value(1, "drive_work_per_a_cg_J"),
                1e-3 * value(1, "drive_work_per_a_cg_J"));
    EXPECT_NEAR(value(1, "stored_fraction"), 1.0, 1e-3);
    EXPECT_EQ(rows[1].at("steady_energy"), "false");

    // `tribosph analyze` recomputes them from the time series and the run's facts (here from a
    // summary that has lost them all but start_travel_m).
    const fs::path rest = out / rows[1].at("dir");
    const auto before = nlohmann::json::parse(read_text(rest / "summary.json"));
    const char* recomputed[] = {
        "window_start_m",   "stick_fraction",    "mean_cof_stderr",
        "mean_cof_periods", "stored_per_a_cg_J", "interface_loss_per_a_cg_J",
        "blocks",           "steady_energy"};
    auto stripped = before;
    for (const char* key : recomputed) stripped.erase(key);
    write_text(rest / "summary.json", stripped.dump());
    const Result again = run_tribosph("analyze " + quote(rest), dir.io, "analyze");
    ASSERT_EQ(again.status, 0) << again.err;
    const auto after = nlohmann::json::parse(read_text(rest / "summary.json"));
    for (const char* key : recomputed) EXPECT_EQ(after.at(key), before.at(key)) << key;
    EXPECT_EQ(after.at("start_travel_m"), before.at("start_travel_m"));
    // With another [analysis] rule given to analyze: the window starts where it says.
    const Result fixed = run_tribosph(
        "analyze " + quote(rest) +
            " --set 'analysis.window_start=\"fixed\"' --set analysis.window_start_um=1.5",
        dir.io, "fixed");
    ASSERT_EQ(fixed.status, 0) << fixed.err;
    const auto moved = nlohmann::json::parse(read_text(rest / "summary.json"));
    EXPECT_EQ(moved.at("window_start_rule"), "fixed");
    EXPECT_NEAR(moved.at("window_start_m").get<double>(), 1.5e-6, 0.05e-6);
    // analyze takes no key of the run itself.
    const Result bad = run_tribosph("analyze " + quote(rest) + " --set run.steps=3", dir.io, "bad");
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(Contains(bad.err, "analyze takes [analysis] keys only")) << bad.err;
}

TEST(SweepCli, AJobArrayOfTwoCasesCollectsTheLocalTable) {
    // `--slurm` writes the array script and runs nothing; its per-case command, run for task 1
    // and 2 (as Slurm would, SLURM_ARRAY_TASK_ID set), then `--collect`, gives the table of
    // `tribosph sweep` run here, but for the wall times.
    TempDir dir;
    const fs::path sweep = write_sweep(dir, R"(
[set]
"run.steps" = 3
"run.threads" = 1
[grid]
"load.normal_load_uN" = [0.1, 0.2]
)");
    const fs::path local = dir.work / "local", array = dir.work / "array";
    ASSERT_EQ(run_tribosph("sweep " + quote(sweep) + " --out " + quote(local) + " --quiet", dir.io,
                           "local")
                  .status,
              0);
    Result r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(array) +
                                " --slurm --cpus-per-task 2 --time 01:00:00 --partition short",
                            dir.io, "slurm");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string script = read_text(array / "slurm-array.sh");
    EXPECT_TRUE(Contains(script, "#SBATCH --array=1-2\n"));
    EXPECT_TRUE(Contains(script, "#SBATCH --cpus-per-task=2\n"));
    EXPECT_TRUE(Contains(script, "#SBATCH --time=01:00:00\n"));
    EXPECT_TRUE(Contains(script, "#SBATCH --partition=short\n"));
    EXPECT_TRUE(Contains(script, "--case \"${SLURM_ARRAY_TASK_ID}\""));
    EXPECT_EQ(listing(array), (std::set<std::string>{"slurm-array.sh", "sweep.toml"}));
    // The tasks leave the sweep.toml that --slurm wrote as it is (tasks start at once, and
    // replacing it they would race on its temporary file): with its replacement made to fail,
    // they still run.
    for (const std::string task : {"2", "1", "1"}) {  // the last: a completed case does nothing
        const fs::path log = dir.io / ("task" + task + ".log");
        const std::string cmd =
            "TRIBOSPH_FAIL_WRITE=sweep.toml:rename SLURM_ARRAY_TASK_ID=" + task + " bash " +
            quote(array / "slurm-array.sh") + " >" + quote(log) + " 2>&1";
        const int raw = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << read_text(log);
    }
    EXPECT_FALSE(fs::exists(array / "sweep.csv"));  // the tasks leave the table to --collect
    r = run_tribosph("sweep --collect " + quote(array), dir.io, "collect");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto want = read_table(local / "sweep.csv"), got = read_table(array / "sweep.csv");
    ASSERT_EQ(got.size(), 2u);
    ASSERT_EQ(want.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        ASSERT_EQ(got[k].size(), want[k].size());
        for (const auto& [key, value] : want[k])
            if (key != "wall_s" && key != "loop_wall_s" && key != "particle_steps_per_s")
                EXPECT_EQ(got[k].at(key), value) << key << " of case " << k + 1;
    }
    // A case that is not in the sweep, and --collect of a directory that is none.
    r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(array) + " --case 3", dir.io,
                     "case3");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "--case 3: the sweep has cases 1 to 2")) << r.err;
    fs::create_directories(dir.root / "empty");
    r = run_tribosph("sweep --collect " + quote(dir.root / "empty"), dir.io, "nosweep");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "is it a sweep directory")) << r.err;
}

TEST(SweepCli, UnstableCaseExitsThreeAndIsTabulated) {
    TempDir dir;
    // dt = 2000 ps (Courant number about 5) blows up within a few steps.
    const fs::path sweep = write_sweep(dir, R"(
[set]
"run.steps" = 30
"run.threads" = 1
[[case]]
"run.dt_ps" = 2000.0
)");
    const fs::path out = dir.work / "out";
    const Result r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(out), dir.io);
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(Contains(r.err, "case 1/1 done (unstable) case-001_dt_ps=2000.0: numerical"));
    const auto rows = read_table(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].at("state"), "unstable");
    EXPECT_EQ(rows[0].at("run.dt_ps"), "2000.0");
}

TEST(SweepCli, BadKeyExitsTwoAndCreatesNothing) {
    TempDir dir;
    const fs::path sweep = write_sweep(dir, R"(
[grid]
"load.normal_load_uN" = [0.05, 0.2]
"interface.kz_overkx" = [0.1]
)");
    const auto before = listing(dir.work);
    const fs::path out = dir.work / "out";
    const Result r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(out), dir.io);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, sweep.string() + ":5"));
    EXPECT_TRUE(Contains(r.err, "interface.kz_overkx"));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(listing(dir.work), before);
}

}  // namespace
}  // namespace tribosph::app
