#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "app/commands.hpp"
#include "app/model_report.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "config/config_writer.hpp"
#include "integrate/simulation.hpp"
#include "integrate/time_step.hpp"
#include "io/file_output.hpp"
#include "io/progress.hpp"
#include "io/run_summary.hpp"
#include "io/state_dump.hpp"
#include "io/timeseries_writer.hpp"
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

void print_start(const config::Config& config, const model::CgModel& cg,
                 const integrate::TimeStep& ts, long steps, long threads) {
    fmt::print(stderr, "tribosph {}: N_l = {}, {} particles, a_CG = {:.6g} um, {} threads\n",
               TRIBOSPH_VERSION, cg.n_l, cg.n_cg, cg.a_cg_m * 1e6, threads);
    fmt::print(stderr, "dt = {:.6g} ps ({}), Courant number {:.3g}; {} steps for {:.6g} um of sliding\n",
               ts.dt * 1e12, config.run.dt_ps ? "fixed" : "auto", ts.courant, steps,
               steps * ts.dt * config.drive.velocity_m_s * 1e6);
    if (ts.warn)
        fmt::print(stderr,
                   "warning: run.dt_ps = {} gives Courant number {:.3g} > run.courant_warn = {:.3g}; "
                   "dt_ps = \"auto\" would use {:.4g} ps (Courant {:.3g})\n",
                   *config.run.dt_ps, ts.courant, config.run.courant_warn, ts.auto_dt * 1e12,
                   config.run.courant);
}

double number_or_nan(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

}  // namespace

int run_command(const RunOptions& options) {
    // Everything that can be wrong with the input is checked before anything is written.
    const auto config = config::load_config(options.config, options.overrides);
    io::check_output_directory(options.out, options.force);
    const auto cg = model::build_cg_model(config.material, config.model, config.sph);
    const auto ts = integrate::choose_time_step(config, cg);
    const long steps = integrate::total_steps(config, ts.dt);
    if (steps <= 0)
        throw config::ConfigError("run.steps = 0 and drive.velocity_m_s = 0: set run.steps > 0");
    const long threads = configure_threads(config.run.threads);
    if (!options.quiet) print_start(config, cg, ts, steps, threads);

    integrate::Simulation sim(config);
    std::filesystem::create_directories(options.out);
    io::write_file_atomically(options.out / "config.toml", config::to_toml(config));
    std::filesystem::remove(options.out / "last_good_state.csv");

    io::RunInfo info;
    info.n_particles = cg.n_cg;
    info.steps_planned = steps;
    info.dt_s = sim.dt();
    info.auto_dt_s = sim.auto_dt();
    info.courant = ts.courant;
    info.a_cg_m = cg.a_cg_m;
    info.velocity_m_s = config.drive.velocity_m_s;
    info.threads = threads;

    io::TimeseriesWriter series(options.out / "timeseries.csv");
    analysis::EnergyLedger ledger;
    analysis::Observables obs = sim.observe();
    ledger.start(obs);
    series.write(0, sim.state().time, config.drive.velocity_m_s, obs, ledger, sim.contacts());

    io::Progress progress(steps, options.quiet);
    const auto start = std::chrono::steady_clock::now();
    for (long n = 1; n <= steps; ++n) {
        sim.step();
        if (auto problem = sim.check_stability()) {
            info.state = "unstable";
            info.message = fmt::format("numerical instability at step {} (t = {:.6g} ns): {}", n,
                                       sim.state().time * 1e9, *problem);
            io::write_state_csv(options.out / "last_good_state.csv", sim.last_good_state(), sim.tags());
            break;
        }
        obs = sim.observe();
        ledger.advance(obs, sim.dt());
        if (n % config.run.output_every == 0 || n == steps)
            series.write(n, sim.state().time, config.drive.velocity_m_s, obs, ledger, sim.contacts());
        progress.update(n, sim.state().time, obs.cof);
    }
    progress.finish();
    info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    info.steps = sim.steps_done() - (info.state == "unstable" ? 1 : 0);
    info.particle_steps_per_s = info.wall_s > 0 ? static_cast<double>(cg.n_cg) * sim.steps_done() / info.wall_s : 0;
    info.neighbour_rebuilds = static_cast<long>(sim.neighbour_rebuilds());

    const auto summary = io::write_summary(options.out, info);
    if (info.state == "unstable") {
        fmt::print(stderr, "error: {}\nthe last good state (step {}) is in {}\n", info.message,
                   info.steps, (options.out / "last_good_state.csv").string());
        return exit_unstable;
    }
    if (!options.quiet)
        fmt::print(stderr,
                   "done: {} steps in {:.1f} s ({:.3g} particle-steps/s), {} neighbour-list builds\n"
                   "mean CoF {:.4g}, ratio of means {:.4g}, stick-slip period {:.4g} um (a_CG {:.4g} um)\n",
                   info.steps, info.wall_s, info.particle_steps_per_s, info.neighbour_rebuilds,
                   number_or_nan(summary, "mean_cof"), number_or_nan(summary, "ratio_of_means_cof"),
                   number_or_nan(summary, "stick_slip_period_m") * 1e6, cg.a_cg_m * 1e6);
    return exit_completed;
}

}  // namespace tribosph::app
