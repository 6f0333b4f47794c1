#include <fmt/format.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "app/commands.hpp"
#include "app/sweep_runner.hpp"
#include "app/sweep_slurm.hpp"
#include "app/sweep_spec.hpp"
#include "app/sweep_table.hpp"
#include "config/config_error.hpp"
#include "io/file_output.hpp"
#include "io/output_error.hpp"

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

/// Whether `file` holds exactly `content`.
bool holds(const fs::path& file, const std::string& content) {
    std::ifstream in(file, std::ios::binary);
    return in && std::string(std::istreambuf_iterator<char>(in), {}) == content;
}

/// The sweep directory's copy of the spec, written unless it holds it already: the tasks of a
/// job array (`--case`) start at once in one directory and must not replace the copy that
/// `--slurm` or another task wrote (each would write the same temporary file); a task that
/// loses the race to write it first finds it written.
void write_sweep_copy(const fs::path& file, const std::string& content) {
    if (holds(file, content)) return;
    try {
        io::write_file_atomically(file, content);
    } catch (const io::OutputError&) {
        if (!holds(file, content)) throw;
    }
}

std::size_t count(const SweepRun& run, CaseState state) {
    return static_cast<std::size_t>(
        std::count_if(run.cases.begin(), run.cases.end(),
                      [&](const CaseOutcome& o) { return o.state == state; }));
}

/// Cases run at once share the machine's cores: unless OMP_NUM_THREADS says otherwise, each case
/// that leaves run.threads at 0 gets cores / jobs threads (at least 1), not all of them. The
/// thread count does not change a case's results (bit-identical for any count).
void share_the_cores(std::size_t jobs, bool quiet) {
    if (jobs < 2 || std::getenv("OMP_NUM_THREADS") != nullptr) return;
    const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
    const unsigned each = std::max(1U, cores / static_cast<unsigned>(jobs));
    setenv("OMP_NUM_THREADS", std::to_string(each).c_str(), 1);
    if (!quiet)
        fmt::print(stderr, "sweep: {} cases at a time on {} cores: OMP_NUM_THREADS={} for each\n",
                   jobs, cores, each);
}

/// The exit status of a sweep that ended as `run` says (its cases that ran or were skipped).
int sweep_status(const SweepRun& run, bool table_failed) {
    if (run.signal == SIGINT) return exit_sigint;
    if (run.signal != 0) return exit_sigterm;
    if (count(run, CaseState::output_failed) > 0 || table_failed) return exit_output_failed;
    if (count(run, CaseState::failed) + count(run, CaseState::interrupted) > 0) return exit_failure;
    return count(run, CaseState::unstable) > 0 ? exit_unstable : exit_completed;
}

/// `tribosph sweep --collect DIR`: DIR/sweep.csv from DIR/sweep.toml and the cases' summaries.
int collect_sweep(const fs::path& dir, bool quiet) {
    if (!fs::is_regular_file(dir / "sweep.toml"))
        throw config::ConfigError(fmt::format(
            "--collect {}: no {} (is it a sweep directory, written by `tribosph sweep`?)",
            dir.string(), (dir / "sweep.toml").string()));
    const SweepSpec spec = load_sweep(dir / "sweep.toml");
    std::vector<nlohmann::json> summaries;
    std::size_t found = 0;
    for (const auto& c : spec.cases) {
        summaries.push_back(read_case_summary(dir / c.name));
        found += summaries.back().is_object();
    }
    io::write_file_atomically(dir / "sweep.csv", sweep_table_csv(spec, summaries));
    if (!quiet)
        fmt::print(stderr, "sweep: {} of {} cases have a summary; {}\n", found, spec.cases.size(),
                   (dir / "sweep.csv").string());
    return exit_completed;
}

}  // namespace

int sweep_command(const SweepOptions& options) {
    if (!options.collect.empty()) return collect_sweep(options.collect, options.quiet);
    // Every case's configuration is checked before anything is written or run.
    if (options.jobs < 1)
        throw config::ConfigError(fmt::format("--jobs {}: must be at least 1", options.jobs));
    const SweepSpec spec = load_sweep(options.sweep);
    const std::vector<std::string> configs = validate_sweep(spec);
    const auto n = static_cast<long>(spec.cases.size());
    if (options.case_number < 0 || options.case_number > n)
        throw config::ConfigError(
            fmt::format("--case {}: the sweep has cases 1 to {}", options.case_number, n));
    if (options.slurm && options.slurm_options.cpus_per_task < 1)
        throw config::ConfigError(fmt::format("--cpus-per-task {}: must be at least 1",
                                              options.slurm_options.cpus_per_task));
    io::check_writable_place(options.out, "--out");

    io::create_directories(options.out);
    write_sweep_copy(options.out / "sweep.toml", spec.resolved_toml);
    if (options.slurm) {
        const fs::path out = fs::absolute(options.out).lexically_normal();
        const fs::path script = out / "slurm-array.sh";
        io::write_file_atomically(
            script, slurm_array_script(fs::read_symlink("/proc/self/exe"), out, spec.cases.size(),
                                       options.slurm_options));
        fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec,
                        fs::perm_options::add);
        fmt::print("{}\nsubmit it with: sbatch {}\n", script.string(), script.string());
        return exit_completed;
    }
    if (options.case_number > 0) {
        // One job-array task: this case alone, no table (the tasks run at once; --collect
        // writes it when they have ended).
        SweepRunOptions pool{options.out, 1, options.quiet, {}};
        pool.only_case = static_cast<std::size_t>(options.case_number - 1);
        SweepRun run = run_sweep_cases(spec, configs, pool);
        const CaseOutcome mine = run.cases[*pool.only_case];
        run.cases = {mine};
        return sweep_status(run, false);
    }
    const auto table = options.out / "sweep.csv";
    // The table of every case directory as it stands: at the start, after each case, at the end.
    // False (and said) if it cannot be written: then the sweep starts no more cases.
    bool table_failed = false;
    const auto write_table = [&] {
        std::vector<nlohmann::json> summaries;
        for (const auto& c : spec.cases)
            summaries.push_back(read_case_summary(options.out / c.name));
        try {
            io::write_file_atomically(table, sweep_table_csv(spec, summaries));
            return true;
        } catch (const io::OutputError& e) {
            fmt::print(stderr, "error: {}\n", e.what());
            table_failed = true;
            return false;
        }
    };
    if (!write_table()) return exit_output_failed;
    share_the_cores(static_cast<std::size_t>(options.jobs), options.quiet);
    const SweepRunOptions pool{options.out, static_cast<std::size_t>(options.jobs), options.quiet,
                               [&](std::size_t) { return write_table(); }};
    const SweepRun run = run_sweep_cases(spec, configs, pool);
    write_table();

    const std::size_t failed = count(run, CaseState::failed);
    const std::size_t unstable = count(run, CaseState::unstable);
    const std::size_t output_failed = count(run, CaseState::output_failed);
    const std::size_t interrupted = count(run, CaseState::interrupted);
    if (!options.quiet)
        fmt::print(stderr,
                   "sweep: {} cases: {} completed, {} unstable, {} failed, {} output failed, {} "
                   "interrupted or not started; {}\n",
                   spec.cases.size(), count(run, CaseState::completed), unstable, failed,
                   output_failed, interrupted, table.string());
    return sweep_status(run, table_failed);
}

}  // namespace tribosph::app
