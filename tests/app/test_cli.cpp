// End-to-end tests of the `tribosph` executable (SPEC §9): exit statuses, error messages, the
// output-directory rules, `model --json`, the files a short run writes, `analyze`, thread-count
// independence, --quiet and the Courant warning for the paper's dt.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "config/config_loader.hpp"
#include "io/csv_table.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = TRIBOSPH_SOURCE_DIR;
const fs::path kReference16k = kSource / "configs/paper/reference-16k.toml";
const fs::path kReference432k = kSource / "configs/paper/reference-432k.toml";
const fs::path kPaperDt16k = kSource / "configs/paper/paper-dt-16k.toml";

using e2e::Contains;
using e2e::listing;
using e2e::quote;
using e2e::read_text;
using e2e::Result;
using e2e::run_tribosph;
using e2e::TempDir;
using e2e::write_text;

nlohmann::json read_json(const fs::path& p) {
    return nlohmann::json::parse(read_text(p));
}

/// The summary.json keys that SPEC §9 requires.
const char* const kSummaryKeys[] = {"n_particles",
                                    "steps",
                                    "dt_s",
                                    "courant",
                                    "a_cg_m",
                                    "mean_cof",
                                    "ratio_of_means_cof",
                                    "mean_abs_cof",
                                    "mean_F_fri_N",
                                    "mean_F_nor_N",
                                    "cof_amplitude",
                                    "stick_slip_period_m",
                                    "stick_slip_period_spread_m",
                                    "bottom_vx_min_m_s",
                                    "bottom_vx_max_m_s",
                                    "energy_balance_error",
                                    "wall_s",
                                    "loop_wall_s",
                                    "particle_steps_per_s",
                                    "neighbour_rebuilds",
                                    "state"};

/// The summary fields that `analyze` recomputes from the time series (everything except the
/// facts of the run itself).
std::vector<std::string> analysis_keys(const nlohmann::json& summary) {
    static const std::set<std::string> run_facts = {"n_particles",
                                                    "steps",
                                                    "steps_planned",
                                                    "dt_s",
                                                    "auto_dt_s",
                                                    "courant",
                                                    "a_cg_m",
                                                    "velocity_m_s",
                                                    "wall_s",
                                                    "loop_wall_s",
                                                    "particle_steps_per_s",
                                                    "neighbour_rebuilds",
                                                    "threads",
                                                    "integrator",
                                                    "dt_limited_by",
                                                    "c_max_m_s",
                                                    "state",
                                                    "message",
                                                    "tribosph_commit",
                                                    "checkpoint_commit"};
    std::vector<std::string> keys;
    for (const auto& [k, v] : summary.items())
        if (!run_facts.count(k)) keys.push_back(k);
    return keys;
}

/// Same JSON value: numbers within 1e-12 relative, null = null, everything else exactly.
::testing::AssertionResult SameJson(const std::string& key, const nlohmann::json& a,
                                    const nlohmann::json& b) {
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        if (std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y)))
            return ::testing::AssertionSuccess();
    } else if (a == b) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << key << ": " << a.dump() << " vs " << b.dump();
}

/// Every column of two time series equal within `rel` (relative to the larger magnitude of the
/// two values, with a floor of 1e-9 of the column's largest magnitude for values near zero).
void expect_same_series(const io::CsvTable& a, const io::CsvTable& b, double rel) {
    ASSERT_EQ(a.names, b.names);
    for (std::size_t c = 0; c < a.names.size(); ++c) {
        const auto& x = a.columns[c];
        const auto& y = b.columns[c];
        ASSERT_EQ(x.size(), y.size()) << a.names[c];
        double col_max = 0;
        for (double v : x) col_max = std::max(col_max, std::abs(v));
        double worst = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double scale = std::max({std::abs(x[i]), std::abs(y[i]), 1e-9 * col_max});
            const double d = std::abs(x[i] - y[i]);
            if (scale > 0) worst = std::max(worst, d / scale);
            EXPECT_LE(d, rel * scale)
                << a.names[c] << " row " << i << ": " << x[i] << " vs " << y[i];
        }
        ::testing::Test::RecordProperty("max_rel_diff_" + a.names[c], std::to_string(worst));
    }
}

// ---------------------------------------------------------------------------------------------
// Bad input: exit status 2, a message naming the key and the line, nothing written.

struct BadCase {
    const char* what;
    const char* toml;
    std::vector<std::string> must_contain;  ///< besides the file name
};

TEST(CliBadInput, ExitTwoNamesKeyAndLineWritesNothing) {
    const BadCase cases[] = {
        {"unknown key", "[sph]\netaa = 1.3\n", {":2", "sph.etaa", "sph.eta'"}},
        {"wrong type",
         "[material]\nshear_modulus_GPa = \"fifty\"\n",
         {":2", "material.shear_modulus_GPa", "fifty"}},
        {"zero positive-required",
         "[material]\n\nshear_modulus_GPa = 0.0\n",
         {":3", "material.shear_modulus_GPa", "0.0"}},
        {"negative eta", "[sph]\neta = -1\n", {":2", "sph.eta", "-1"}},
        {"negative dt", "[run]\ndt_ps = -5\n", {":2", "run.dt_ps", "-5"}},
        {"n_l does not fit", "[model]\n\nn_l = 1600\n", {":3", "model.n_l", "1600", "1500"}},
        {"malformed TOML", "[sph]\neta = 1.2\nav_A = = 0.1\n", {":3"}},
        {"non-integer", "[run]\nsteps = 2.5\n", {":2", "run.steps", "2.5"}},
        {"unknown material",
         "[slider]\nmaterial = \"Unobtainium\"\n",
         {":2", "slider.material", "Unobtainium", "Ag, Al, Au, Cr, Cu, Fe, Mo, Ni, W"}},
        {"non-cubic lattice",
         "[substrate]\nmaterial = { lattice = \"hcp\", a_angstrom = 3.21, atomic_mass_g_mol = "
         "24.3, "
         "density_g_cm3 = 1.74, shear_modulus_GPa = 17.0, bulk_modulus_GPa = 45.0 }\n",
         {":2", "substrate.material", "hcp", "cubic"}},
        {"material without a key",
         "[slider]\nmaterial = { lattice = \"fcc\", a_angstrom = 3.6 }\n",
         {":2", "slider.material", "atomic_mass_g_mol", "missing"}},
        {"a material whose cells do not fit",
         "[slider]\nmaterial = \"Cu\"\n",
         {"model.slider_um", "slider", "cubic cells of 3.6149 angstrom"}},
        {"n_l leaves the slider without a whole layer",
         "[slider]\nn_l = 60000\n",
         {":2", "slider.n_l", "60000", "slider z", "0.5 CG cells", "nearest valid n_l = 30000"}},
        {"a turned periodic slider",
         "[model]\nperiodic_x = true\nslider_um = [51.3, 17.1, 8.55]\n[slider]\n"
         "lattice_angle_deg = 10\n",
         {":5", "slider.lattice_angle_deg", "does not repeat"}},
    };
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.what);
        TempDir dir;
        const fs::path config = dir.work / "bad.toml";
        write_text(config, c.toml);
        const fs::path out = dir.work / "out";
        // (The --set only bounds the run should a bad file be accepted; it is a different key.)
        const Result r = run_tribosph(
            "run " + quote(config) + " --out " + quote(out) + " --set run.sliding_um=0.01", dir.io);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_TRUE(Contains(r.err, config.string()));
        for (const auto& part : c.must_contain) EXPECT_TRUE(Contains(r.err, part));
        EXPECT_FALSE(fs::exists(out)) << "--out was created";
        EXPECT_EQ(listing(dir.work), std::set<std::string>{"bad.toml"});
        // `model` rejects it the same way.
        const Result m = run_tribosph("model " + quote(config), dir.io, "model");
        EXPECT_EQ(m.status, 2) << m.err;
        for (const auto& part : c.must_contain) EXPECT_TRUE(Contains(m.err, part));
    }
}

TEST(CliBadInput, MissingFileAndBadSet) {
    TempDir dir;
    const fs::path missing = dir.work / "no_such.toml";
    const fs::path out = dir.work / "out";
    Result r = run_tribosph("run " + quote(missing) + " --out " + quote(out), dir.io);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "no_such.toml"));
    EXPECT_FALSE(fs::exists(out));

    r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(out) + " --set sph.etaa=1.3",
                     dir.io);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "--set sph.etaa=1.3"));
    EXPECT_TRUE(Contains(r.err, "sph.eta'"));
    EXPECT_FALSE(fs::exists(out));

    r = run_tribosph(
        "run " + quote(kReference16k) + " --out " + quote(out) + " --set model.n_l=1600", dir.io);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "model.n_l"));
    EXPECT_TRUE(Contains(r.err, "1500"));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(listing(dir.work).empty());

    // A missing required argument is bad input too.
    r = run_tribosph("run " + quote(kReference16k), dir.io);
    EXPECT_EQ(r.status, 2) << r.err;
}

TEST(CliOutDir, NonEmptyRefusedUnlessForce) {
    TempDir dir;
    const fs::path out = dir.work / "out";
    fs::create_directories(out);
    write_text(out / "keep.txt", "precious");
    const std::string args =
        "run " + quote(kReference16k) + " --out " + quote(out) + " --set run.steps=1 --quiet";
    Result r = run_tribosph(args, dir.io, "refused");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, out.string()));
    EXPECT_TRUE(Contains(r.err, "--force"));
    EXPECT_EQ(listing(out), std::set<std::string>{"keep.txt"});
    EXPECT_EQ(read_text(out / "keep.txt"), "precious");

    r = run_tribosph(args + " --force", dir.io, "forced");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    EXPECT_TRUE(fs::exists(out / "config.toml"));
    EXPECT_EQ(read_text(out / "keep.txt"), "precious");

    // An existing empty directory is accepted without --force.
    const fs::path empty = dir.work / "empty";
    fs::create_directories(empty);
    r = run_tribosph(
        "run " + quote(kReference16k) + " --out " + quote(empty) + " --set run.steps=1 --quiet",
        dir.io, "empty");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(empty / "summary.json"));
}

// ---------------------------------------------------------------------------------------------

TEST(CliModel, JsonParticleCounts) {
    TempDir dir;
    Result r = run_tribosph("model " + quote(kReference16k) + " --json", dir.io, "m16k");
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("n_cg").get<long>(), 16000);
    EXPECT_EQ(j.at("n_f").get<long>(), 400);
    EXPECT_NEAR(j.at("a_cg_m").get<double>(), 0.855e-6, 1e-12 * 0.855e-6);
    EXPECT_NEAR(j.at("m_cg_kg").get<double>(), 5.0076e-15, 1e-4 * 5.0076e-15);
    EXPECT_NEAR(j.at("n_atom").get<double>(), 864e12, 1e-9 * 864e12);

    r = run_tribosph("model " + quote(kReference432k) + " --json", dir.io, "m432k");
    ASSERT_EQ(r.status, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("n_cg").get<long>(), 432000);
    EXPECT_EQ(j.at("n_f").get<long>(), 3600);
    EXPECT_NEAR(j.at("a_cg_m").get<double>(), 0.285e-6, 1e-12 * 0.285e-6);

    // --set applies to `model` too; nothing is written.
    r = run_tribosph("model " + quote(kReference16k) + " --json --set model.n_l=2000", dir.io,
                     "m2000");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).at("n_cg").get<long>(), 54000);
    EXPECT_TRUE(listing(dir.work).empty());
}

// ---------------------------------------------------------------------------------------------
// One short real run shared by the tests of this suite: reference-16k, 20 steps, --quiet.

class CliShortRun : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir();
        run_dir_ = dir_->work / "run";
        result_ = new Result(run_tribosph("run " + quote(kReference16k) + " --out " +
                                              quote(run_dir_) + " --set run.steps=20 --quiet",
                                          dir_->io, "short"));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete dir_;
        result_ = nullptr;
        dir_ = nullptr;
    }
    void SetUp() override { ASSERT_EQ(result_->status, 0) << result_->err; }

    static TempDir* dir_;
    static fs::path run_dir_;
    static Result* result_;
};

TempDir* CliShortRun::dir_ = nullptr;
fs::path CliShortRun::run_dir_;
Result* CliShortRun::result_ = nullptr;

TEST_F(CliShortRun, QuietPrintsNothingOnStderr) {
    EXPECT_EQ(result_->err, "");
    EXPECT_EQ(listing(run_dir_), (std::set<std::string>{"checkpoint.h5", "config.toml",
                                                        "summary.json", "timeseries.csv"}));
}

TEST_F(CliShortRun, TimeseriesRowsAndColumns) {
    const io::CsvTable t = io::read_csv_table(run_dir_ / "timeseries.csv");
    for (const char* c : {"step", "time_s", "sliding_m", "F_fri_N", "F_nor_N", "CoF"})
        EXPECT_TRUE(t.has(c)) << c;
    // SPEC §6 columns too: kinetic energy and the number of interface contacts.
    EXPECT_TRUE(t.has("E_kin_J"));
    EXPECT_TRUE(t.has("contacts"));
    const auto& step = t.column("step");
    ASSERT_EQ(step.size(), 21u);  // steps 0..20, output_every = 1
    const nlohmann::json s = read_json(run_dir_ / "summary.json");
    const double dt = s.at("dt_s").get<double>();
    for (std::size_t i = 0; i < step.size(); ++i) {
        EXPECT_EQ(step[i], static_cast<double>(i));
        EXPECT_NEAR(t.column("time_s")[i], i * dt, 1e-12 * 20 * dt);
        EXPECT_NEAR(t.column("sliding_m")[i], 100.0 * i * dt, 1e-12 * 2000 * dt);
        const double fri = t.column("F_fri_N")[i], nor = t.column("F_nor_N")[i];
        EXPECT_TRUE(std::isfinite(fri) && std::isfinite(nor));
        EXPECT_NEAR(t.column("CoF")[i], fri / nor, 1e-12 * std::abs(fri / nor) + 1e-300);
    }
    // At t = 0 the slider is one a_CG above the substrate, inside the interface range h0: the
    // N_f = 400 bottom particles touch the substrate and are pushed up.
    EXPECT_EQ(t.column("contacts")[0], 400.0);
    EXPECT_GT(t.column("F_nor_N")[0], 0.0);
}

TEST_F(CliShortRun, SummaryHasSpecKeys) {
    const nlohmann::json s = read_json(run_dir_ / "summary.json");
    for (const char* k : kSummaryKeys) EXPECT_TRUE(s.contains(k)) << k;
    EXPECT_EQ(s.at("n_particles").get<long>(), 16000);
    EXPECT_EQ(s.at("steps").get<long>(), 20);
    EXPECT_EQ(s.at("state").get<std::string>(), "completed");
    EXPECT_NEAR(s.at("a_cg_m").get<double>(), 0.855e-6, 1e-12 * 0.855e-6);
    // dt = "auto": Courant number run.courant = 0.7 on the longitudinal wave,
    // c_L = sqrt(4/3) c_shear with p = 0: dt = 0.7 h0 / c_L ≈ 242.2 ps
    EXPECT_NEAR(s.at("courant").get<double>(), 0.7, 1e-9);
    EXPECT_EQ(s.at("integrator").get<std::string>(), "staggered");
    EXPECT_NEAR(s.at("c_max_m_s").get<double>(), std::sqrt(4.0 / 3.0) * 2584.4, 0.5);
    EXPECT_EQ(s.at("dt_limited_by").get<std::string>(), "longitudinal wave");
    EXPECT_NEAR(s.at("dt_s").get<double>(), 0.7 * 1.03259e-6 / (std::sqrt(4.0 / 3.0) * 2584.4),
                1e-3 * 2.422e-10);
    EXPECT_GT(s.at("wall_s").get<double>(), 0.0);
    // the step loop alone: inside the run's wall time, which adds the first row and the checkpoint
    EXPECT_GT(s.at("loop_wall_s").get<double>(), 0.0);
    EXPECT_LT(s.at("loop_wall_s").get<double>(), s.at("wall_s").get<double>());
    EXPECT_GT(s.at("particle_steps_per_s").get<double>(), 0.0);
    EXPECT_GE(s.at("neighbour_rebuilds").get<long>(), 1);
    EXPECT_TRUE(s.at("energy_balance_error").is_number());
}

TEST_F(CliShortRun, ConfigTomlRerunsToSameSeries) {
    const fs::path config = run_dir_ / "config.toml";
    // The written config is the effective one: it parses to the reference plus the --set.
    const auto written = config::load_config(config, {});
    const auto expected = config::load_config(kReference16k, {"run.steps=20"});
    EXPECT_EQ(config::load_config(config, {}).run.steps, 20);
    EXPECT_EQ(written.model.n_l, expected.model.n_l);
    EXPECT_DOUBLE_EQ(written.interface.kx_over_K, expected.interface.kx_over_K);
    EXPECT_FALSE(written.run.dt_ps.has_value());

    const fs::path again = dir_->work / "again";
    const Result r = run_tribosph("run " + quote(config) + " --out " + quote(again) + " --quiet",
                                  dir_->io, "again");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_series(io::read_csv_table(run_dir_ / "timeseries.csv"),
                       io::read_csv_table(again / "timeseries.csv"), 1e-12);
    EXPECT_EQ(read_json(again / "summary.json").at("steps").get<long>(), 20);
}

TEST_F(CliShortRun, AnalyzeReproducesSummary) {
    const nlohmann::json original = read_json(run_dir_ / "summary.json");
    const auto keys = analysis_keys(original);
    ASSERT_GE(keys.size(), 10u);

    // Copy the run and strip the analysis fields: `analyze` must recompute them all.
    const fs::path copy = dir_->work / "copy";
    fs::create_directories(copy);
    fs::copy_file(run_dir_ / "timeseries.csv", copy / "timeseries.csv");
    nlohmann::json facts = original;
    for (const auto& k : keys) facts.erase(k);
    write_text(copy / "summary.json", facts.dump(2));

    const Result r = run_tribosph("analyze " + quote(copy), dir_->io, "analyze");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json again = read_json(copy / "summary.json");
    for (const auto& k : keys) {
        ASSERT_TRUE(again.contains(k)) << k;
        EXPECT_TRUE(SameJson(k, again.at(k), original.at(k)));
    }
    for (const char* k : kSummaryKeys) EXPECT_TRUE(again.contains(k)) << k;
    // the run's binary stays named (analyze rewrites the analysis, not the run's facts)
    EXPECT_EQ(again.at("tribosph_commit"), original.at("tribosph_commit"));
    // Not vacuous: the energy budget is a number in both.
    EXPECT_TRUE(original.at("energy_balance_error").is_number());
    // It also prints the summary.
    EXPECT_TRUE(SameJson("stdout", nlohmann::json::parse(r.out).at("energy_balance_error"),
                         original.at("energy_balance_error")));
}

TEST_F(CliShortRun, AnalyzeMeansOverWindow) {
    // 20 steps slide 0.08 µm < a_CG, so the default window is empty (means null). With
    // a_cg_m set to 4 nm in a copy the window starts at ~row 1: the means become numbers that
    // must agree with each other and with the series.
    const fs::path copy = dir_->work / "window";
    fs::create_directories(copy);
    fs::copy_file(run_dir_ / "timeseries.csv", copy / "timeseries.csv");
    nlohmann::json facts = read_json(run_dir_ / "summary.json");
    EXPECT_TRUE(facts.at("mean_cof").is_null());
    facts["a_cg_m"] = 4e-9;
    write_text(copy / "summary.json", facts.dump(2));
    const Result r = run_tribosph("analyze " + quote(copy), dir_->io, "window");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json s = read_json(copy / "summary.json");
    ASSERT_TRUE(s.at("mean_F_nor_N").is_number()) << s.dump(2);
    const io::CsvTable t = io::read_csv_table(copy / "timeseries.csv");
    const auto& nor = t.column("F_nor_N");
    const auto& vx = t.column("bottom_vx_m_s");
    const double fri_mean = s.at("mean_F_fri_N").get<double>(),
                 nor_mean = s.at("mean_F_nor_N").get<double>();
    EXPECT_NEAR(s.at("ratio_of_means_cof").get<double>(), fri_mean / nor_mean,
                1e-12 * std::abs(fri_mean / nor_mean));
    EXPECT_GE(nor_mean, *std::min_element(nor.begin(), nor.end()));
    EXPECT_LE(nor_mean, *std::max_element(nor.begin(), nor.end()));
    EXPECT_GE(s.at("bottom_vx_min_m_s").get<double>(), *std::min_element(vx.begin(), vx.end()));
    EXPECT_LE(s.at("bottom_vx_max_m_s").get<double>(), *std::max_element(vx.begin(), vx.end()));
    EXPECT_LE(s.at("bottom_vx_min_m_s").get<double>(), s.at("bottom_vx_max_m_s").get<double>());
    EXPECT_GE(s.at("mean_abs_cof").get<double>(),
              std::abs(s.at("mean_cof").get<double>()) * (1 - 1e-12));
}

TEST(CliAnalyze, NotARunDirectoryIsBadInput) {
    TempDir dir;
    Result r = run_tribosph("analyze " + quote(dir.work / "nothing"), dir.io, "none");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "nothing"));
    // A summary but no time series: still bad input (SPEC §9: 2), and nothing is written.
    write_text(dir.work / "summary.json", "{}");
    r = run_tribosph("analyze " + quote(dir.work), dir.io, "no_series");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "timeseries.csv"));
    EXPECT_EQ(read_text(dir.work / "summary.json"), "{}");
    EXPECT_EQ(listing(dir.work), std::set<std::string>{"summary.json"});
}

// ---------------------------------------------------------------------------------------------

TEST(CliThreads, OneAndTwoThreadsGiveSameSeries) {
    TempDir dir;
    const fs::path one = dir.work / "t1", two = dir.work / "t2";
    const std::string base = "run " + quote(kReference16k) + " --set run.steps=50 --quiet";
    Result r = run_tribosph(base + " --set run.threads=1 --out " + quote(one), dir.io, "t1");
    ASSERT_EQ(r.status, 0) << r.err;
    r = run_tribosph(base + " --set run.threads=2 --out " + quote(two), dir.io, "t2");
    ASSERT_EQ(r.status, 0) << r.err;
    const io::CsvTable a = io::read_csv_table(one / "timeseries.csv");
    const io::CsvTable b = io::read_csv_table(two / "timeseries.csv");
    ASSERT_EQ(a.column("step").size(), 51u);
    expect_same_series(a, b, 1e-12);
    const nlohmann::json sa = read_json(one / "summary.json"), sb = read_json(two / "summary.json");
    EXPECT_EQ(sa.at("threads").get<long>(), 1);
    EXPECT_EQ(sb.at("threads").get<long>(), 2);
    EXPECT_EQ(sa.at("neighbour_rebuilds"), sb.at("neighbour_rebuilds"));
    for (const auto& k : analysis_keys(sa)) EXPECT_TRUE(SameJson(k, sa.at(k), sb.at(k)));
}

TEST(CliCourant, PaperDtRunsAndALargerStepWarns) {
    TempDir dir;
    const fs::path out = dir.work / "paper";
    const Result r = run_tribosph(
        "run " + quote(kPaperDt16k) + " --out " + quote(out) + " --set run.steps=30", dir.io);
    // The staggered scheme takes the paper's 285 ps (below run.courant_warn = 1.0).
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(Contains(r.err, "warning"));
    const nlohmann::json s = read_json(out / "summary.json");
    // C = c_L dt / h0 = sqrt(4/3 · 52.5e9/7860) · 285e-12 / 1.03259e-6 ≈ 0.824 (SPEC §5 gives
    // 0.71 on the shear wave)
    EXPECT_NEAR(s.at("courant").get<double>(), 0.8237, 0.002);
    EXPECT_NEAR(s.at("dt_s").get<double>(), 285e-12, 1e-9 * 285e-12);

    // 400 ps (C = 1.156) is beyond run.courant_warn: it warns, naming C and the auto value.
    const Result w =
        run_tribosph("run " + quote(kPaperDt16k) + " --out " + quote(dir.work / "large") +
                         " --set run.steps=5 --set run.dt_ps=400.0",
                     dir.io, "large");
    EXPECT_TRUE(w.status == 0 || w.status == 3) << w.status << "\n" << w.err;
    EXPECT_TRUE(Contains(w.err, "warning"));
    EXPECT_TRUE(Contains(w.err, "Courant"));
    EXPECT_TRUE(Contains(w.err, "400"));
    EXPECT_TRUE(Contains(w.err, "auto"));

    // The reference (auto dt) does not warn.
    const Result q = run_tribosph(
        "run " + quote(kReference16k) + " --out " + quote(dir.work / "auto") + " --set run.steps=1",
        dir.io, "auto");
    EXPECT_EQ(q.status, 0) << q.err;
    EXPECT_FALSE(Contains(q.err, "warning"));
    EXPECT_FALSE(q.err.empty());  // without --quiet it reports dt and progress
}

}  // namespace
}  // namespace tribosph
