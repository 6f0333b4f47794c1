#pragma once

// Helpers of the end-to-end tests that run the `tribosph` executable on run directories
// (test_cli.cpp, test_sweep.cpp, test_restart.cpp, test_signals.cpp, test_mpi_run.cpp): a temporary
// directory per test, running the executable with captured output or as a child process to
// signal, reading files, and listing a directory with the contents of its files.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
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
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/csv_table.hpp"

extern char** environ;

namespace tribosph::e2e {

namespace fs = std::filesystem;

inline const fs::path kReference16k =
    fs::path(TRIBOSPH_SOURCE_DIR) / "configs/paper/reference-16k.toml";

inline std::string quote(const fs::path& p) {
    std::string s = "'";
    for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return s + "'";
}

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

/// A fresh directory per test (or suite), removed at the end: `work` for configurations and run
/// directories, `io` (outside `work`, so that `work` can be listed) for captured output.
struct TempDir {
    fs::path root, work, io;
    explicit TempDir(const std::string& tag = "") {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = "tribosph_" + tag;
        if (info) name += std::string(info->test_suite_name()) + "_" + info->name();
        name += "_" + std::to_string(::getpid()) + "_" +
                std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
        std::replace(name.begin(), name.end(), '/', '_');
        root = fs::temp_directory_path() / name;
        work = root / "work";
        io = root / "io";
        fs::create_directories(work);
        fs::create_directories(io);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

struct Result {
    int status = -1;  ///< exit status, or -1 if the process did not exit normally
    std::string out, err;
};

/// Runs `tribosph ARGS` (ARGS already shell-quoted), after `launcher` (e.g. an mpirun command
/// line, shell-quoted) if one is given; stdout and stderr go to files in `io`.
inline Result run_tribosph(const std::string& args, const fs::path& io,
                           const std::string& tag = "cmd", const std::string& launcher = "") {
    const fs::path out = io / (tag + ".stdout"), err = io / (tag + ".stderr");
    const std::string cmd = (launcher.empty() ? "" : launcher + " ") + quote(TRIBOSPH_BINARY) +
                            " " + args + " >" + quote(out) + " 2>" + quote(err);
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
}

/// The paths under `dir`, relative to it (files and directories).
inline std::set<std::string> listing(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        names.insert(fs::relative(e.path(), dir).string());
    return names;
}

/// Every file under `dir` (relative path) with its contents: equal before and after means
/// nothing was touched.
inline std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_text(e.path());
    return files;
}

/// Number of complete lines of a file (0 if absent).
inline long count_lines(const fs::path& p) {
    const std::string text = read_text(p);
    return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

/// `tribosph ARGS...` as a child process (stdout to /dev/null, stderr to the file `err`), to be
/// signalled while it runs; killed and reaped at destruction if still running. `launcher` (e.g.
/// mpirun and its options, the program's full path first) comes before tribosph.
class Child {
  public:
    Child(const std::vector<std::string>& args, const fs::path& err,
          const std::vector<std::string>& launcher = {}) {
        std::vector<std::string> all = launcher;
        all.emplace_back(TRIBOSPH_BINARY);
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        spawned_ = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) == 0;
        posix_spawn_file_actions_destroy(&actions);
    }
    ~Child() {
        if (running()) {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    bool spawned() const { return spawned_; }
    pid_t pid() const { return pid_; }
    bool running() {
        if (!spawned_ || reaped_) return false;
        int raw = 0;
        if (::waitpid(pid_, &raw, WNOHANG) == pid_) reaped_ = true, raw_ = raw;
        return !reaped_;
    }
    void signal(int sig) const { ::kill(pid_, sig); }
    /// Exit status, or -(signal) if killed by a signal.
    int wait() {
        if (!reaped_) ::waitpid(pid_, &raw_, 0), reaped_ = true;
        return WIFEXITED(raw_) ? WEXITSTATUS(raw_) : -WTERMSIG(raw_);
    }

  private:
    pid_t pid_ = -1;
    bool spawned_ = false, reaped_ = false;
    int raw_ = 0;
};

/// Waits until `series` (a timeseries.csv) has `rows` rows below its header; false if the child
/// ended first or 120 s passed.
inline bool wait_for_rows(Child& child, const fs::path& series, long rows) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
        if (count_lines(series) >= rows + 1) return true;
        if (!child.running()) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
}

inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// Every column of the time series `other` within `tolerance` of the largest magnitude of its
/// column in `reference`, row by row; the columns named in `tolerances` within theirs.
inline void expect_same_series(const fs::path& reference, const fs::path& other, double tolerance,
                               const std::map<std::string, double>& tolerances = {}) {
    const auto a = io::read_csv_table(reference), b = io::read_csv_table(other);
    ASSERT_EQ(a.names, b.names);
    for (const auto& name : a.names) {
        const auto found = tolerances.find(name);
        const double column_tolerance = found == tolerances.end() ? tolerance : found->second;
        const auto &x = a.column(name), &y = b.column(name);
        ASSERT_EQ(x.size(), y.size()) << name;
        double scale = 0, worst = 0;
        for (const double v : x) scale = std::max(scale, std::abs(v));
        for (std::size_t k = 0; k < x.size(); ++k) worst = std::max(worst, std::abs(x[k] - y[k]));
        EXPECT_LE(worst, column_tolerance * scale)
            << other << ": " << name << " deviates by " << worst << " of scale " << scale;
    }
}

/// Compares two time series as text, row by row (bit-identical numbers print identically).
inline void expect_same_rows(const std::string& expected, const std::string& actual) {
    std::istringstream a(expected), b(actual);
    std::string la, lb;
    long row = 0;
    while (std::getline(a, la)) {
        ASSERT_TRUE(std::getline(b, lb)) << "row " << row << " missing: " << la;
        ASSERT_EQ(la, lb) << "row " << row;
        ++row;
    }
    EXPECT_FALSE(std::getline(b, lb)) << "extra row " << row << ": " << lb;
}

}  // namespace tribosph::e2e
