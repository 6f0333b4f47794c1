// tribosph: coarse-grained SPH sliding friction of micron-scale iron.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <exception>
#include <optional>

#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "config/config_writer.hpp"
#include "io/output_error.hpp"
#include "io/source_commit.hpp"
#include "parallel/communicator.hpp"

namespace {

/// Prints an error: once (on the root rank) for bad input, which every rank finds alike.
void print_error(const char* what, bool every_rank) {
    const auto comm = tribosph::parallel::Communicator::world();
    if (comm.size() > 1 && every_rank)
        fmt::print(stderr, "error (rank {} of {}): {}\n", comm.rank(), comm.size(), what);
    else if (comm.is_root())
        fmt::print(stderr, "error: {}\n", what);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace tribosph::app;
    // Past a file-size limit (ulimit -f) a write then fails with EFBIG, reported like a full
    // disk (exit status 4, the file named), instead of SIGXFSZ ending the process.
    std::signal(SIGXFSZ, SIG_IGN);
    std::optional<tribosph::parallel::MpiSession> mpi;
    try {
        mpi.emplace(argc, argv);
    } catch (const std::exception& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return exit_failure;
    }
    CLI::App app{"tribosph: coarse-grained SPH sliding friction of micron-scale iron"};
    app.set_version_flag("--version", fmt::format("tribosph {} ({})", TRIBOSPH_VERSION,
                                                  tribosph::io::source_commit()));
    app.require_subcommand(1);

    ModelOptions model;
    auto* model_cmd = app.add_subcommand("model", "build the CG model and print its numbers");
    model_cmd->add_option("CONFIG", model.config, "configuration file (TOML)")->required();
    model_cmd->add_option("--set", model.overrides,
                          "override a key: section.key=value (TOML value)");
    model_cmd->add_flag("--json", model.json, "print JSON");
    model_cmd->add_option("--ranks", model.ranks, "memory estimate per rank of a run on P ranks")
        ->check(CLI::PositiveNumber);

    RunOptions run;
    auto* run_cmd =
        app.add_subcommand("run", "run a simulation (on N MPI ranks under mpirun -np N)");
    auto* run_config = run_cmd->add_option("CONFIG", run.config, "configuration file (TOML)");
    auto* run_out =
        run_cmd->add_option("--out", run.out, "run directory (must be absent or empty)");
    auto* run_force =
        run_cmd->add_flag("--force", run.force, "write into a non-empty run directory");
    run_cmd
        ->add_option("--restart", run.restart,
                     "continue the run in DIR from DIR/checkpoint.h5 (instead of CONFIG --out)")
        ->excludes(run_config)
        ->excludes(run_out)
        ->excludes(run_force);
    run_cmd->add_option("--set", run.overrides, "override a key: section.key=value (TOML value)");
    run_cmd->add_flag("--quiet", run.quiet, "no progress or messages on stderr");

    std::filesystem::path analyze_dir;
    auto* analyze_cmd =
        app.add_subcommand("analyze", "recompute DIR/summary.json from DIR/timeseries.csv");
    analyze_cmd->add_option("DIR", analyze_dir, "run directory")->required();
    std::vector<std::string> analyze_overrides;
    analyze_cmd->add_option("--set", analyze_overrides,
                            "override an [analysis] key of DIR/config.toml: analysis.key=value");

    SweepOptions sweep;
    auto* sweep_cmd = app.add_subcommand("sweep", "run a grid or a list of cases (docs/sweeps.md)");
    auto* sweep_file = sweep_cmd->add_option("SWEEP", sweep.sweep, "sweep file (TOML)");
    auto* sweep_out = sweep_cmd->add_option("--out", sweep.out,
                                            "sweep directory (created; resumed if it exists)");
    sweep_cmd->add_option("--jobs", sweep.jobs, "cases run at once (default 1)");
    sweep_cmd->add_flag("--quiet", sweep.quiet, "no progress on stderr");
    auto* sweep_case = sweep_cmd->add_option(
        "--case", sweep.case_number,
        "run case K (1-based) only, as a job-array task does; sweep.csv is left to --collect");
    auto* sweep_slurm = sweep_cmd->add_flag(
        "--slurm", sweep.slurm, "write OUT/slurm-array.sh (one case per array task), run nothing");
    sweep_cmd
        ->add_option("--cpus-per-task", sweep.slurm_options.cpus_per_task,
                     "--slurm: threads of each case (default 1)")
        ->needs(sweep_slurm);
    sweep_cmd->add_option("--time", sweep.slurm_options.time, "--slurm: each task's time limit")
        ->needs(sweep_slurm);
    sweep_cmd->add_option("--partition", sweep.slurm_options.partition, "--slurm: the partition")
        ->needs(sweep_slurm);
    sweep_cmd->add_option("--account", sweep.slurm_options.account, "--slurm: the account")
        ->needs(sweep_slurm);
    sweep_cmd
        ->add_option("--collect", sweep.collect,
                     "write DIR/sweep.csv from the summaries of its cases (after a job array)")
        ->excludes(sweep_file)
        ->excludes(sweep_out)
        ->excludes(sweep_case)
        ->excludes(sweep_slurm);
    sweep_slurm->excludes(sweep_case);

    auto* config_cmd = app.add_subcommand("config", "print the default configuration (every key)");
    bool markdown = false;
    config_cmd->add_flag("--markdown", markdown, "print the key reference as a Markdown table");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : exit_bad_input;
    }
    try {
        if (*model_cmd) return model_command(model);
        if (*run_cmd) return run_command(run);
        if (*analyze_cmd) return analyze_command(analyze_dir, analyze_overrides);
        if (*sweep_cmd) {
            if (tribosph::parallel::MpiSession::launched())
                throw tribosph::config::ConfigError(
                    "sweep: start it without mpirun (its cases are separate processes; run one "
                    "case under MPI with mpirun -np N tribosph run)");
            if (sweep.collect.empty() && (sweep.sweep.empty() || sweep.out.empty()))
                throw tribosph::config::ConfigError(
                    "sweep: give SWEEP and --out DIR (or --collect DIR)");
            return sweep_command(sweep);
        }
        if (*config_cmd) {
            fmt::print("{}", markdown ? tribosph::config::reference_markdown()
                                      : tribosph::config::to_toml(tribosph::config::Config{}));
            return exit_completed;
        }
    } catch (const tribosph::config::ConfigError& e) {
        print_error(e.what(), false);
        return exit_bad_input;
    } catch (const tribosph::io::OutputError& e) {
        // Only the root rank writes.
        print_error(e.what(), true);
        tribosph::parallel::abort_all(exit_output_failed);
        return exit_output_failed;
    } catch (const std::exception& e) {
        // May be one rank's alone: the others would wait for it in a collective.
        print_error(e.what(), true);
        tribosph::parallel::abort_all(exit_failure);
        return exit_failure;
    }
    return exit_failure;
}
