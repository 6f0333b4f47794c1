// `tribosph run --restart DIR`: every check before anything in DIR is touched.
#include <fmt/format.h>

#include <stdexcept>

#include "app/config_match.hpp"
#include "app/memory_check.hpp"
#include "app/run_setup.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "io/checkpoint.hpp"
#include "io/file_output.hpp"
#include "io/input_error.hpp"
#include "io/snapshot_writer.hpp"
#include "io/timeseries_resume.hpp"
#include "model/cg_model.hpp"
#include "model/lattice_builder.hpp"

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

/// The first per-particle tag that differs, or an empty string.
std::string first_tag_difference(const particles::ParticleTags& a,
                                 const particles::ParticleTags& b) {
    auto check = [](const char* name, const auto& x, const auto& y) -> std::string {
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i] != y[i]) return fmt::format("tag {} of particle {}", name, i);
        return {};
    };
    for (const std::string& d :
         {check("mass", a.mass, b.mass), check("x0", a.x0, b.x0), check("y0", a.y0, b.y0),
          check("z0", a.z0, b.z0), check("body", a.body, b.body), check("layer", a.layer, b.layer),
          check("fixed", a.fixed, b.fixed)})
        if (!d.empty()) return d;
    return {};
}

/// Throws io::InputError unless the checkpoint `c` (read from `file`) was written by a run of
/// the model that `sim` was built from with `config`.
void check_same_model(const io::Checkpoint& c, const fs::path& file, const fs::path& config_file,
                      const config::Config& config, const integrate::Simulation& sim) {
    const auto n = static_cast<std::size_t>(sim.cg().n_cg);
    if (c.simulation.state.size() != n)
        throw io::InputError(
            fmt::format("{} holds {} particles, but the model of {} has {}: the checkpoint is of a "
                        "different model",
                        file.string(), c.simulation.state.size(), config_file.string(), n));
    config::Config saved;
    try {
        saved = config::parse_config(c.config_toml, file.string() + " (config_toml)", {});
    } catch (const config::ConfigError& e) {
        throw io::InputError(fmt::format("{}: the configuration stored in it does not load: {}",
                                         file.string(), e.what()));
    }
    const auto diffs = restart_config_differences(saved, config);
    if (!diffs.empty()) {
        std::string list;
        for (const auto& d : diffs) list += "\n  " + d;
        throw io::InputError(fmt::format(
            "{} was written with a different configuration than {} (and --set):{}\nonly the run "
            "length, the output cadences, the threads and the bounds may change on restart",
            file.string(), config_file.string(), list));
    }
    particles::ParticleState lattice;
    particles::ParticleTags model_tags;  // of the whole model (sim holds this rank's part)
    model::build_lattice(sim.cg(), config.model, lattice, model_tags);
    const std::string tag = first_tag_difference(c.tags, model_tags);
    if (!tag.empty())
        throw io::InputError(fmt::format(
            "{}: its particles differ from the model built from {} ({}): written by a different "
            "model or tribosph version",
            file.string(), config_file.string(), tag));
}

}  // namespace

RunSetup prepare_restart(const RunOptions& options, const parallel::Communicator& comm) {
    if (!options.config.empty() || !options.out.empty() || options.force)
        throw config::ConfigError(
            "run --restart DIR: give no CONFIG, --out or --force (DIR has them)");
    RunSetup s;
    s.restart = true;
    s.dir = options.restart;
    std::error_code ec;
    if (!fs::is_directory(s.dir, ec))
        throw io::InputError(fmt::format("--restart {}: no such run directory", s.dir.string()));
    io::check_writable_place(s.dir, "--restart");
    const fs::path config_file = s.dir / "config.toml", checkpoint_file = s.dir / "checkpoint.h5";
    s.config = config::load_config(config_file, options.overrides);
    check_memory(s.config, comm, true);
    const io::Checkpoint c = io::read_checkpoint(checkpoint_file);

    s.sim = std::make_unique<integrate::Simulation>(s.config, comm);
    check_same_model(c, checkpoint_file, config_file, s.config, *s.sim);
    try {
        c.simulation.restore(*s.sim);
    } catch (const std::invalid_argument& e) {
        throw io::InputError(fmt::format("{}: {}", checkpoint_file.string(), e.what()));
    }
    s.ledger.restore(c.ledger);

    const integrate::RunLength length = integrate::run_length(s.config);
    s.time_step = length.time_step;
    s.steps = length.steps;
    const long step = c.simulation.steps_done;
    if (step > s.steps)
        throw io::InputError(fmt::format(
            "{} is at step {}, beyond the run's {} steps: raise run.steps (--set run.steps=N)",
            checkpoint_file.string(), step, s.steps));

    s.series_prefix = io::timeseries_prefix(s.dir / "timeseries.csv", step);
    s.snapshots = io::SnapshotWriter::scan(s.dir / "snapshots", step, s.later_snapshots);
    return s;
}

}  // namespace tribosph::app
