#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "app/commands.hpp"
#include "app/run_loop.hpp"
#include "app/run_outputs.hpp"
#include "app/run_setup.hpp"
#include "app/signal_guard.hpp"
#include "integrate/simulation_checkpoint.hpp"
#include "io/output_error.hpp"
#include "io/progress.hpp"
#include "io/run_summary.hpp"
#include "io/source_commit.hpp"
#include "io/state_dump.hpp"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace tribosph::app {
namespace {

long configure_threads(long requested) {
#ifdef _OPENMP
    if (requested > 0) omp_set_num_threads(static_cast<int>(requested));
    return omp_get_max_threads();
#else
    (void)requested;
    return 1;
#endif
}

/// Particles per rank: owned (fewest, most) and ghost copies in all. Collective.
struct DecompositionSize {
    double owned_min = 0, owned_max = 0;
    std::uint64_t ghosts = 0;
};

DecompositionSize decomposition_size(const integrate::Simulation& sim) {
    const auto& d = sim.decomposition();
    const auto& comm = sim.comm();
    const auto owned = static_cast<double>(d.owned_count());
    return {comm.min(owned), comm.max(owned),
            comm.sum(static_cast<std::uint64_t>(d.ghost_count()))};
}

void print_start(const RunSetup& setup, long threads, const DecompositionSize& split) {
    const auto& config = setup.config;
    const auto& cg = setup.sim->cg();
    const auto& ts = setup.time_step;
    const int ranks = setup.sim->comm().size();
    const std::string levels =
        cg.slider.n_l == cg.substrate.n_l && cg.slider.a_cg_m == cg.substrate.a_cg_m
            ? fmt::format("N_l = {}, a_CG = {:.6g} um", cg.substrate.n_l, cg.a_cg_m * 1e6)
            : fmt::format("N_l = {} / {}, a_CG = {:.6g} / {:.6g} um (substrate / slider)",
                          cg.substrate.n_l, cg.slider.n_l, cg.a_cg_m * 1e6, cg.slider.a_cg_m * 1e6);
    fmt::print(stderr, "tribosph {} ({}): {}, {} particles, {}{} threads\n", TRIBOSPH_VERSION,
               io::source_commit(), levels, cg.n_cg,
               ranks > 1 ? fmt::format("{} MPI ranks x ", ranks) : "", threads);
    if (ranks > 1) {
        const auto& cuts = setup.sim->decomposition().cuts();
        const auto sub = cuts.shape(particles::Body::substrate);
        const auto sl = cuts.shape(particles::Body::slider);
        fmt::print(
            stderr,
            "decomposition: substrate {} x {}, slider {} x {} blocks (x by y); {:.0f}-{:.0f} "
            "particles owned per rank, {} ghost copies\n",
            sub.px, sub.py, sl.px, sl.py, split.owned_min, split.owned_max, split.ghosts);
    }
    fmt::print(stderr,
               "dt = {:.6g} ps ({}, {} integrator, {} precision), Courant number {:.3g} ({}); {} "
               "steps for {:.6g} um of sliding\n",
               ts.dt * 1e12, config.run.dt_ps ? "fixed" : "auto", config.run.integrator,
               config.run.precision, ts.courant, ts.limited_by, setup.steps,
               setup.sim->force_model().drive_travel(setup.steps * ts.dt) * 1e6);
    if (setup.restart)
        fmt::print(stderr, "continuing {} from its checkpoint at step {} (t = {:.6g} ns)\n",
                   setup.dir.string(), setup.sim->steps_done(), setup.sim->state().time * 1e9);
    if (setup.restart && setup.checkpoint_commit != io::source_commit())
        fmt::print(stderr,
                   "note: the checkpoint was written by tribosph {}, this is {}: the continuation "
                   "is bit-identical to an uninterrupted run only with the same binary\n",
                   setup.checkpoint_commit, io::source_commit());
    if (ts.warn)
        fmt::print(
            stderr,
            "warning: run.dt_ps = {} gives Courant number {:.3g} > run.courant_warn = {:.3g}; "
            "dt_ps = \"auto\" would use {:.4g} ps (Courant {:.3g})\n",
            *config.run.dt_ps, ts.courant, config.run.courant_warn, ts.auto_dt * 1e12,
            config.run.courant);
}

io::RunInfo run_info(const RunSetup& setup, long threads) {
    io::RunInfo info;
    info.n_particles = setup.sim->cg().n_cg;
    info.steps_planned = setup.steps;
    info.dt_s = setup.sim->dt();
    info.auto_dt_s = setup.sim->auto_dt();
    info.courant = setup.time_step.courant;
    info.integrator = setup.config.run.integrator;
    info.precision = setup.config.run.precision;
    info.dt_limited_by = setup.time_step.limited_by;
    info.c_max_m_s = setup.time_step.c_max;
    info.a_cg_m = setup.sim->cg().a_cg_m;
    info.layout_x = model::layout_name(setup.sim->cg().layout);
    info.velocity_m_s = setup.config.drive.velocity_m_s;
    const auto& forces = setup.sim->force_model();
    info.start_travel_m = forces.drive_travel(forces.start_duration());
    info.threads = threads;
    info.ranks = setup.sim->comm().size();
    info.tribosph_commit = io::source_commit();
    info.checkpoint_commit = setup.checkpoint_commit;
    return info;
}

double number_or_nan(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

/// The end of a run after an output failure `e`: the root rank (which alone writes its own files,
/// while a checkpoint or snapshot fails on every rank together) says what failed and what is
/// kept, tries to write summary.json ("state": "output_failed"; it may fail too on a full disk,
/// and then says so) and ends every rank with exit status 4; the other ranks wait for that. No
/// new checkpoint is written: the time series may lack the failed row, and the last whole
/// checkpoint together with the series up to it is what a restart continues.
int stop_after_output_failure(const RunSetup& setup, io::RunInfo info, const io::OutputError& e,
                              std::optional<long> checkpoint) {
    if (const auto& comm = setup.sim->comm(); !comm.is_root()) {
        comm.barrier();  // which the root rank never joins: it ends this one (MPI_Abort)
        return exit_output_failed;
    }
    const std::string restart = fmt::format("tribosph run --restart {}", setup.dir.string());
    const std::string kept =
        checkpoint ? fmt::format(
                         "the last whole checkpoint is {} (step {}); make room and "
                         "continue with: {}",
                         (setup.dir / "checkpoint.h5").string(), *checkpoint, restart)
                   : std::string(
                         "no checkpoint was written (run.checkpoint_every sets how often "
                         "one is); make room and start the run again");
    fmt::print(stderr, "error: {}\nthe run stopped after step {} of {}; {}\n", e.what(), info.steps,
               info.steps_planned, kept);
    if (info.message.empty())
        info.message = e.what();
    else
        info.message += fmt::format("; then {}", e.what());
    info.state = "output_failed";
    if (e.file().filename() != "summary.json.tmp" && e.file().filename() != "summary.json") {
        try {
            io::write_summary(setup.dir, info, setup.config.analysis);
            fmt::print(stderr, "{} written (\"state\": \"output_failed\")\n",
                       (setup.dir / "summary.json").string());
        } catch (const std::exception& summary_error) {
            fmt::print(stderr, "summary.json could not be written either: {}\n",
                       summary_error.what());
        }
    }
    parallel::abort_all(exit_output_failed);
    return exit_output_failed;
}

}  // namespace

int run_command(const RunOptions& options) {
    // Everything that can be wrong with the input is checked before anything is written (by
    // every rank: they read the same files and reach the same verdict).
    const auto comm = parallel::Communicator::world();
    RunSetup setup =
        options.restart.empty() ? prepare_new_run(options, comm) : prepare_restart(options, comm);
    comm.barrier();  // no rank writes before every rank has checked the directory
    auto& sim = *setup.sim;
    const long threads = configure_threads(setup.config.run.threads);
    const bool quiet = options.quiet || !comm.is_root();  // only the root rank speaks
    const DecompositionSize split = decomposition_size(sim);
    if (!quiet) print_start(setup, threads, split);

    SignalGuard signals;  // from here on SIGINT/SIGTERM end the run with its state saved
    RunOutputs outputs(setup);
    io::RunInfo info = run_info(setup, threads);
    info.ghost_particles = static_cast<long>(split.ghosts);
    const long first_step = sim.steps_done();
    io::Progress progress(setup.steps, quiet);
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    std::optional<clock::time_point> loop_start, loop_end;
    // What the run has done so far, for summary.json (no collective: an output failure leaves
    // the root rank alone).
    const auto account = [&] {
        const auto now = clock::now();
        info.wall_s = std::chrono::duration<double>(now - start).count();
        if (loop_start)
            info.loop_wall_s =
                std::chrono::duration<double>(loop_end.value_or(now) - *loop_start).count();
        const double stepped = static_cast<double>(sim.steps_done() - first_step);
        info.particle_steps_per_s = info.wall_s > 0 ? info.n_particles * stepped / info.wall_s : 0;
        info.neighbour_rebuilds = static_cast<long>(sim.neighbour_rebuilds());
        info.steps = sim.steps_done();
    };
    LoopEnd end;
    bool looped = false;
    try {
        outputs.start();
        loop_start = clock::now();
        end = run_loop(setup, outputs, signals, progress);
        loop_end = clock::now();
        looped = true;
        progress.finish();
        if (end.state == "unstable") {
            // Keep the last good state: as CSV, and (rates re-evaluated there) as the checkpoint.
            io::write_state_csv(setup.dir / "last_good_state.csv", sim.last_good_state(),
                                sim.tags(), comm);
            integrate::SimulationCheckpoint::rewind_to_last_good(sim);
        }
        outputs.write_checkpoint();
        outputs.finish();
    } catch (const io::OutputError& e) {
        if (!looped) progress.finish();
        account();
        return stop_after_output_failure(setup, info, e, outputs.checkpoint_step());
    }
    account();
    info.ghost_particles = static_cast<long>(decomposition_size(sim).ghosts);
    info.state = end.state;
    info.message = end.message;
    if (!comm.is_root())
        return end.state == "unstable"      ? exit_unstable
               : end.state == "interrupted" ? 128 + end.signal
                                            : exit_completed;

    nlohmann::json summary;
    try {
        summary = io::write_summary(setup.dir, info, setup.config.analysis);
    } catch (const io::OutputError& e) {
        return stop_after_output_failure(setup, info, e, outputs.checkpoint_step());
    }
    if (end.state == "unstable") {
        fmt::print(stderr, "error: {}\nthe last good state (step {}) is in {} and {}\n",
                   info.message, info.steps, (setup.dir / "last_good_state.csv").string(),
                   (setup.dir / "checkpoint.h5").string());
        return exit_unstable;
    }
    if (end.state == "interrupted") {
        fmt::print(stderr, "{}\nstate saved in {}\n", info.message,
                   (setup.dir / "checkpoint.h5").string());
        return 128 + end.signal;
    }
    if (!quiet) {
        fmt::print(
            stderr,
            "done: {} steps in {:.1f} s ({:.3g} particle-steps/s), {} neighbour-list builds\n"
            "{}; stick-slip period {:.4g} um (a_CG {:.4g} um)\n",
            info.steps, info.wall_s, info.particle_steps_per_s, info.neighbour_rebuilds,
            io::friction_headline(summary), number_or_nan(summary, "stick_slip_period_m") * 1e6,
            info.a_cg_m * 1e6);
        if (const std::string note = io::near_zero_note(summary); !note.empty())
            fmt::print(stderr, "{}\n", note);
    }
    return exit_completed;
}

}  // namespace tribosph::app
