#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tribosph::app {

/// Exit statuses (SPEC §9).
enum ExitStatus : int {
    exit_completed = 0,
    exit_failure = 1,
    exit_bad_input = 2,
    exit_unstable = 3,
    exit_output_failed = 4,
    exit_sigint = 130,
    exit_sigterm = 143,
};

struct ModelOptions {
    std::filesystem::path config;
    std::vector<std::string> overrides;
    bool json = false;
    int ranks = 1;  ///< the memory estimate is per rank of a run on this many
};

struct RunOptions {
    std::filesystem::path config;
    std::filesystem::path out;
    std::filesystem::path restart;  ///< continue the run in this directory (instead of config/out)
    std::vector<std::string> overrides;
    bool force = false;
    bool quiet = false;
};

/// `tribosph sweep --slurm`: the job array's resources (sbatch options).
struct SlurmOptions {
    long cpus_per_task = 1;  ///< OpenMP threads of each case
    std::string time;        ///< --time of each array task ("" = the cluster's default)
    std::string partition;   ///< --partition ("" = the default)
    std::string account;     ///< --account ("" = the default)
};

struct SweepOptions {
    std::filesystem::path sweep;  ///< the sweep file (TOML, app/sweep_spec.hpp)
    std::filesystem::path out;    ///< the sweep directory: one sub-directory per case
    long jobs = 1;                ///< cases run at once (>= 1)
    bool quiet = false;
    long case_number = 0;  ///< > 0: run only this case (1-based; a job-array task), no table
    bool slurm = false;    ///< write OUT/slurm-array.sh instead of running
    SlurmOptions slurm_options;
    std::filesystem::path collect;  ///< non-empty: write this sweep directory's sweep.csv
};

/// `tribosph model`: builds the CG model and prints its table (SPEC §1), no simulation.
int model_command(const ModelOptions& options);
/// `tribosph run`: runs a simulation into a directory (SPEC §9 outputs), or continues one from
/// its checkpoint (`--restart DIR`).
int run_command(const RunOptions& options);
/// `tribosph analyze DIR [--set analysis.key=value]...`: recomputes DIR/summary.json from
/// DIR/timeseries.csv with the [analysis] options of DIR/config.toml and the overrides.
int analyze_command(const std::filesystem::path& dir, const std::vector<std::string>& overrides);
/// `tribosph sweep`: runs the cases of a sweep file, each as a child `tribosph run`, and
/// tabulates their summaries in DIR/sweep.csv.
int sweep_command(const SweepOptions& options);

}  // namespace tribosph::app
