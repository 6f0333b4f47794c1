#pragma once

// Runs the cases of a sweep as child processes `tribosph run` of the same executable, up to
// `jobs` at a time, so that a crash or an instability of one case does not stop the others.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/sweep_spec.hpp"

namespace tribosph::app {

/// How a case ended (output_failed: exit status 4, an output could not be written).
enum class CaseState { completed, unstable, failed, output_failed, interrupted };

/// The outcome of one case.
struct CaseOutcome {
    CaseState state = CaseState::interrupted;  ///< interrupted also: never started
    bool skipped = false;                      ///< finished by an earlier sweep, not run again
    std::string detail;                        ///< one line for the progress report
};

struct SweepRunOptions {
    std::filesystem::path out;  ///< the sweep directory; case k runs in out / cases[k].name
    std::size_t jobs = 1;       ///< cases run at once
    bool quiet = false;         ///< no progress lines on stderr
    /// Called after each case that ran here has ended (with its index), e.g. to rewrite the
    /// table; returns false to start no more cases.
    std::function<bool(std::size_t)> case_ended;
    /// Set: only this case (its index) is considered, the others neither run nor reported.
    std::optional<std::size_t> only_case;
};

/// The outcomes of the cases, in case order, and the signal (SIGINT, SIGTERM) that stopped the
/// sweep, or 0.
struct SweepRun {
    std::vector<CaseOutcome> cases;
    int signal = 0;
};

/// Runs every case of `spec` that has not finished yet: `/proc/self/exe run BASE --out
/// OUT/<case> --set k=v ... --force --quiet`, its stdout and stderr going to OUT/<case>/run.log.
/// A case is finished if OUT/<case>/summary.json says "completed" or "unstable" and
/// OUT/<case>/config.toml equals `configs[k]` (its effective configuration, validate_sweep).
/// An unfinished case with that configuration and a checkpoint.h5 (an interrupted run) is
/// continued from it: `run --restart OUT/<case> --quiet`, appending to run.log; other case
/// directories are run again from the start. Prints "case k/n started|resumed|done|skipped ..."
/// lines.
/// SIGINT or SIGTERM stops the launching of cases, is passed on to the running ones (each in
/// its own process group) and ends the call once they have exited. A case that ends with
/// exit status 4 (an output could not be written: the disk is likely shared and full) stops the
/// launching too, and the running cases are let finish.
SweepRun run_sweep_cases(const SweepSpec& spec, const std::vector<std::string>& configs,
                         const SweepRunOptions& options);

/// The parsed DIR/summary.json, or null if it is missing or not valid JSON.
nlohmann::json read_case_summary(const std::filesystem::path& dir);

/// "completed", "unstable", "failed", "output_failed" or "interrupted".
const char* to_string(CaseState state);

}  // namespace tribosph::app
