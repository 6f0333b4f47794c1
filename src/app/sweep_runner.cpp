#include "app/sweep_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <thread>

#include "app/commands.hpp"
#include "app/sweep_progress.hpp"
#include "io/file_output.hpp"
#include "io/output_error.hpp"
#include "io/run_summary.hpp"

extern char** environ;

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

/// How often the pool looks for finished cases and signals.
constexpr auto poll_interval = std::chrono::milliseconds(50);

/// The SIGINT or SIGTERM received while cases run (0: none), set by record_signal().
volatile std::sig_atomic_t caught_signal = 0;

void record_signal(int sig) {
    caught_signal = sig;
}

/// Records SIGINT and SIGTERM in `caught_signal` while alive; restores the previous handlers.
class SignalCatcher {
  public:
    SignalCatcher() {
        caught_signal = 0;
        struct sigaction sa {};
        sa.sa_handler = record_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int_);
        sigaction(SIGTERM, &sa, &old_term_);
    }
    ~SignalCatcher() {
        sigaction(SIGINT, &old_int_, nullptr);
        sigaction(SIGTERM, &old_term_, nullptr);
    }
    SignalCatcher(const SignalCatcher&) = delete;
    SignalCatcher& operator=(const SignalCatcher&) = delete;

  private:
    using Action = struct sigaction;
    Action old_int_{}, old_term_{};
};

/// posix_spawn settings of a case: stdin from /dev/null, stdout and stderr to `log` (truncated,
/// or appended to), its own
/// process group (a terminal's Ctrl-C reaches only the sweep, which passes it on once), default
/// SIGINT/SIGTERM handling and no blocked signals.
class SpawnSetup {
  public:
    SpawnSetup(const std::string& log, bool append) {
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, log.c_str(),
                                         O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        posix_spawnattr_init(&attr);
        sigset_t none, defaults;
        sigemptyset(&none);
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGINT);
        sigaddset(&defaults, SIGTERM);
        posix_spawnattr_setsigmask(&attr, &none);
        posix_spawnattr_setsigdefault(&attr, &defaults);
        posix_spawnattr_setpgroup(&attr, 0);
        posix_spawnattr_setflags(
            &attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attr);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;

    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attr;
};

/// Starts `tribosph run` for case `c` in `dir` (which exists), from the start or, if `resume`,
/// from dir/checkpoint.h5; returns its process id.
pid_t spawn_case(const SweepSpec& spec, const SweepCase& c, const fs::path& dir, bool resume) {
    std::vector<std::string> args = {"tribosph", "run"};
    if (resume) {
        args.insert(args.end(), {"--restart", dir.string()});
    } else {
        args.insert(args.end(), {spec.base.string(), "--out", dir.string()});
        for (const auto& o : spec.overrides(c)) args.insert(args.end(), {"--set", o});
        args.emplace_back("--force");  // the directory holds run.log already
    }
    args.emplace_back("--quiet");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const SpawnSetup setup((dir / "run.log").string(), resume);
    pid_t pid = 0;
    const int err =
        posix_spawn(&pid, "/proc/self/exe", &setup.actions, &setup.attr, argv.data(), environ);
    if (err != 0)
        throw std::system_error(err, std::generic_category(), "cannot start /proc/self/exe");
    return pid;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string summary_state(const nlohmann::json& summary) {
    if (!summary.is_object() || !summary.contains("state") || !summary["state"].is_string())
        return "";
    return summary["state"].get<std::string>();
}

/// One line about a finished case: the instability message, or the headline friction and the
/// wall time.
std::string describe(const nlohmann::json& summary) {
    if (summary_state(summary) == "unstable" && summary.contains("message") &&
        summary["message"].is_string())
        return summary["message"].get<std::string>();
    const std::string wall = summary.contains("wall_s") && summary["wall_s"].is_number()
                                 ? fmt::format("{:.4g}", summary["wall_s"].get<double>())
                                 : std::string("n/a");
    return fmt::format("{}{}, {} s", io::friction_headline(summary),
                       summary.value("F_nor_near_zero", false) ? " (F_nor near zero)" : "", wall);
}

CaseOutcome finished_outcome(const nlohmann::json& summary, bool skipped) {
    const CaseState state =
        summary_state(summary) == "unstable" ? CaseState::unstable : CaseState::completed;
    return {state, skipped, describe(summary)};
}

/// The last non-empty line of `text` (npos + 1 == 0: the whole text if it has one line).
std::string last_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text.substr(text.rfind('\n') + 1);
}

/// The last line of `text` that starts with "error: " (what went wrong, not what the run said
/// after it), else its last line.
std::string error_line(const std::string& text) {
    std::istringstream lines(text);
    std::string found;
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("error: ", 0) == 0) found = line;
    return found.empty() ? last_line(text) : found;
}

/// The outcome of a case from its wait status and directory.
CaseOutcome exited_outcome(int status, const fs::path& dir) {
    if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        if (code == exit_completed || code == exit_unstable) {
            const auto summary = read_case_summary(dir);
            if (summary_state(summary) == (code == exit_completed ? "completed" : "unstable"))
                return finished_outcome(summary, false);
        }
        if (code == exit_sigint || code == exit_sigterm)
            return {CaseState::interrupted, false, "interrupted"};
        if (code == exit_output_failed)
            return {CaseState::output_failed, false,
                    fmt::format("exit status 4 (an output could not be written): {}",
                                error_line(read_text(dir / "run.log")))};
        return {CaseState::failed, false,
                fmt::format("exit status {}: {}", code, last_line(read_text(dir / "run.log")))};
    }
    const int sig = WTERMSIG(status);
    if (sig == SIGINT || sig == SIGTERM)
        return {CaseState::interrupted, false,
                fmt::format("stopped by signal {} ({})", sig, strsignal(sig))};
    return {CaseState::failed, false,
            fmt::format("killed by signal {} ({}); see {}", sig, strsignal(sig),
                        (dir / "run.log").string())};
}

}  // namespace

const char* to_string(CaseState state) {
    switch (state) {
        case CaseState::completed:
            return "completed";
        case CaseState::unstable:
            return "unstable";
        case CaseState::failed:
            return "failed";
        case CaseState::output_failed:
            return "output_failed";
        case CaseState::interrupted:
            return "interrupted";
    }
    return "";
}

nlohmann::json read_case_summary(const fs::path& dir) {
    const std::string text = read_text(dir / "summary.json");
    nlohmann::json summary = nlohmann::json::parse(text, nullptr, false);
    return summary.is_discarded() ? nlohmann::json() : summary;
}

SweepRun run_sweep_cases(const SweepSpec& spec, const std::vector<std::string>& configs,
                         const SweepRunOptions& options) {
    const std::size_t n = spec.cases.size();
    const auto dir = [&](std::size_t k) { return options.out / spec.cases[k].name; };
    SweepProgress progress(n, !options.quiet);
    const auto report = [&](std::size_t k, const char* what, const CaseOutcome& o) {
        if (options.quiet) return;
        progress.clear();
        fmt::print(stderr, "case {}/{} {} ({}) {}: {}\n", k + 1, n, what, to_string(o.state),
                   spec.cases[k].name, o.detail);
    };

    SweepRun run;
    run.cases.resize(n);
    std::vector<std::size_t> pending;
    std::vector<bool> resume(n, false);
    for (std::size_t k = 0; k < n; ++k) {
        if (options.only_case && *options.only_case != k) {
            run.cases[k] = {CaseState::interrupted, true, "not this task's case"};
            continue;
        }
        const auto summary = read_case_summary(dir(k));
        const std::string state = summary_state(summary);
        const bool done = state == "completed" || state == "unstable";
        const bool same_config = read_text(dir(k) / "config.toml") == configs[k];
        if (done && same_config) {
            run.cases[k] = finished_outcome(summary, true);
            continue;
        }
        std::error_code ec;
        resume[k] = same_config && fs::is_regular_file(dir(k) / "checkpoint.h5", ec);
        pending.push_back(k);
    }
    if (!options.quiet && !options.only_case)
        fmt::print(stderr, "sweep: {} cases, {} to run ({} finished before), {} at a time\n", n,
                   pending.size(), n - pending.size(), options.jobs);
    for (std::size_t k = 0; k < n; ++k)
        if (run.cases[k].skipped && (!options.only_case || *options.only_case == k))
            report(k, "skipped", run.cases[k]);

    const SignalCatcher catcher;
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0;
    bool stopped = false;  // no more cases start: an output failure
    // After case k has ended: the callback, and no more cases after an output failure.
    const auto ended = [&](std::size_t k) {
        const bool go_on = !options.case_ended || options.case_ended(k);
        if ((run.cases[k].state == CaseState::output_failed || !go_on) && !stopped) {
            stopped = true;
            if (!options.quiet) {
                progress.clear();
                fmt::print(stderr,
                           "sweep: an output could not be written; no more cases are started "
                           "(make room and run the sweep again to go on)\n");
            }
        }
    };
    while (true) {
        int status = 0;
        pid_t pid = 0;
        while (!running.empty() && (pid = waitpid(-1, &status, WNOHANG)) > 0) {
            const auto it = running.find(pid);
            if (it == running.end()) continue;
            const std::size_t k = it->second;
            running.erase(it);
            progress.ended(k);
            run.cases[k] = exited_outcome(status, dir(k));
            report(k, "done", run.cases[k]);
            ended(k);
        }
        if (caught_signal != 0 && run.signal == 0) {
            run.signal = caught_signal;
            for (const auto& [child, k] : running) kill(child, run.signal);
        }
        while (run.signal == 0 && !stopped && next < pending.size() &&
               running.size() < options.jobs) {
            const std::size_t k = pending[next++];
            try {
                io::create_directories(dir(k));
                // A stale summary must not outlive a failed re-run.
                fs::remove(dir(k) / "summary.json");
                running[spawn_case(spec, spec.cases[k], dir(k), resume[k])] = k;
                progress.started(k, configs[k], dir(k) / "timeseries.csv");
                if (!options.quiet) {
                    progress.clear();
                    fmt::print(stderr, "case {}/{} {} {}\n", k + 1, n,
                               resume[k] ? "resumed from its checkpoint" : "started",
                               spec.cases[k].name);
                }
            } catch (const io::OutputError& e) {
                run.cases[k] = {CaseState::output_failed, false, e.what()};
                report(k, "done", run.cases[k]);
                ended(k);
            } catch (const std::exception& e) {
                run.cases[k] = {CaseState::failed, false, e.what()};
                report(k, "done", run.cases[k]);
                ended(k);
            }
        }
        if (running.empty() && (run.signal != 0 || stopped || next == pending.size())) break;
        progress.update();
        std::this_thread::sleep_for(poll_interval);
    }
    progress.clear();
    return run;
}

}  // namespace tribosph::app
