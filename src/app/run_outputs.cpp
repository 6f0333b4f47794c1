#include "app/run_outputs.hpp"

#include <fmt/format.h>

#include <utility>

#include "config/config_writer.hpp"
#include "integrate/simulation_checkpoint.hpp"
#include "io/checkpoint.hpp"
#include "io/file_output.hpp"

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

/// Writes config.toml and prepares timeseries.csv before the writer opens it: a new run drops
/// the files of an earlier one, a restart cuts the series back to the checkpoint.
const fs::path& prepare_directory(const RunSetup& s, const std::string& config_toml) {
    io::create_directories(s.dir);
    io::write_file_atomically(s.dir / "config.toml", config_toml);
    fs::remove(s.dir / "last_good_state.csv");
    if (s.restart) {
        io::write_file_atomically(s.dir / "timeseries.csv", s.series_prefix);
        for (const auto& f : s.later_snapshots) fs::remove(f);
    } else {
        fs::remove(s.dir / "checkpoint.h5");
        io::SnapshotWriter::remove_series(s.dir / "snapshots");
    }
    return s.dir;
}

/// The relief each shaped body was carved by, surface_<body>.csv: its columns' centres and the
/// relief there (x_um, y_um, relief_um; from the block's low corner), nothing for a flat body.
void write_reliefs(const fs::path& dir, const model::CgModel& cg) {
    for (const auto& [body, name] :
         {std::pair{&cg.substrate, "substrate"}, std::pair{&cg.slider, "slider"}}) {
        if (body->relief.flat() || !body->columns) continue;
        const model::BodyColumns& c = *body->columns;
        std::string text = "x_um,y_um,relief_um\n";
        for (std::size_t k = 0; k < c.size(); ++k)
            text += fmt::format("{:.17g},{:.17g},{:.17g}\n", c.x[k] * 1e6, c.y[k] * 1e6,
                                body->relief.at(c.x[k], c.y[k]) * 1e6);
        io::write_file_atomically(dir / fmt::format("surface_{}.csv", name), text);
    }
}

}  // namespace

RunOutputs::RunOutputs(RunSetup& setup)
    : setup_(setup),
      root_(setup.sim->comm().is_root()),
      config_toml_(config::to_toml(setup.config)) {
    if (setup.restart) checkpoint_step_ = setup.sim->steps_done();
}

void RunOutputs::start() {
    RunSetup& setup = setup_;
    if (root_) {
        const double a = setup.sim->cg().slider.a_cg_m;
        const fs::path dir = prepare_directory(setup, config_toml_);
        series_.emplace(dir / "timeseries.csv", setup.restart, a * a,
                        setup.sim->force_model().load);
        write_reliefs(dir, setup.sim->cg());
    }
    const bool any_snapshots = !setup.snapshots.empty() || !setup.later_snapshots.empty();
    if (setup.config.run.snapshot_every > 0 || any_snapshots)
        snapshots_.emplace(setup.dir / "snapshots", setup.snapshots);
    if (setup.restart) {
        // Drops the snapshots after the checkpoint from the series.
        if (any_snapshots && root_) snapshots_->write_index();
        return;
    }
    const auto& sim = *setup.sim;
    const analysis::Observables o = sim.observe();
    setup.ledger.start(o);
    write_row(0, o);
    if (setup.config.run.snapshot_every > 0) snapshots_->write(sim);
}

void RunOutputs::after_step(long n, const analysis::Observables& o) {
    const auto& run = setup_.config.run;
    if (n % run.output_every == 0 || n == setup_.steps) write_row(n, o);
    if (run.snapshot_every > 0 && n % run.snapshot_every == 0) snapshots_->write(*setup_.sim);
    if (run.checkpoint_every > 0 && n % run.checkpoint_every == 0 && n < setup_.steps)
        write_checkpoint();
}

void RunOutputs::write_row(long n, const analysis::Observables& o) {
    if (!root_) return;
    const auto& sim = *setup_.sim;
    const double time = sim.state().time;
    series_->write(n, time, sim.force_model().drive_travel(time), o, setup_.ledger, sim.contacts());
}

void RunOutputs::write_checkpoint() {
    const auto& sim = *setup_.sim;
    io::write_checkpoint(setup_.dir / "checkpoint.h5",
                         {config_toml_, integrate::SimulationCheckpoint::view_in_place(sim),
                          sim.tags(), setup_.ledger.save()},
                         sim.comm());
    checkpoint_step_ = sim.steps_done();
}

void RunOutputs::finish() {
    if (series_) series_->close();
}

}  // namespace tribosph::app
