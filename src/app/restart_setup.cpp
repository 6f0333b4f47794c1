// `tribosph run --restart DIR`: every check before anything in DIR is touched.
#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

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

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

/// Runs `read` on every rank; if it throws io::InputError on any, every rank throws the message
/// of the lowest such rank (collective), so that all ranks reach the same verdict and exit with
/// status 2 together.
template <class Read>
void on_every_rank(const parallel::Communicator& comm, Read&& read) {
    std::string error;
    bool failed = false;
    try {
        read();
    } catch (const io::InputError& e) {
        error = e.what(), failed = true;
    }
    const int first = comm.size() - 1 - comm.max(failed ? comm.size() - 1 - comm.rank() : -1);
    if (first < comm.size()) throw io::InputError(comm.broadcast_from(error, comm.rank() == first));
}

/// Throws io::InputError unless the checkpoint `c` (its scalars, read from `file`) was written
/// by a run of the model `config` describes.
void check_same_model(const io::Checkpoint& c, const fs::path& file, const fs::path& config_file,
                      const config::Config& config) {
    const auto n = static_cast<std::size_t>(model::build_cg_model(config).n_cg);
    if (c.n_particles != n)
        throw io::InputError(
            fmt::format("{} holds {} particles, but the model of {} has {}: the checkpoint is of a "
                        "different model",
                        file.string(), c.n_particles, config_file.string(), n));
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
}

/// The global ids of the particles `sim` owns (ascending): the rows it reads.
std::vector<std::uint32_t> owned_rows(const integrate::Simulation& sim) {
    std::vector<std::uint32_t> rows;
    const auto& t = sim.tags();
    for (std::size_t i = 0; i < t.gid.size(); ++i)
        if (t.owned[i]) rows.push_back(t.gid[i]);
    return rows;
}

/// Throws io::InputError unless the tags of the checkpoint's rows `saved` (those of the
/// particles `sim` owns, in order) are those of the model `sim` was built from, naming the
/// first that differs over every rank (collective).
void check_same_tags(const particles::ParticleTags& saved, const fs::path& file,
                     const fs::path& config_file, const integrate::Simulation& sim) {
    constexpr const char* names[] = {"mass", "x0", "y0", "z0", "body", "layer", "fixed"};
    constexpr auto none = std::numeric_limits<std::uint64_t>::max();
    const auto& model = sim.tags();
    std::uint64_t first = none;  // gid · 8 + tag
    for (std::size_t i = 0, k = 0; i < model.gid.size() && first == none; ++i) {
        if (!model.owned[i]) continue;
        const bool differs[] = {saved.mass[k] != model.mass[i],  saved.x0[k] != model.x0[i],
                                saved.y0[k] != model.y0[i],      saved.z0[k] != model.z0[i],
                                saved.body[k] != model.body[i],  saved.layer[k] != model.layer[i],
                                saved.fixed[k] != model.fixed[i]};
        for (std::uint64_t t = 0; t < 7 && first == none; ++t)
            if (differs[t]) first = 8 * static_cast<std::uint64_t>(model.gid[i]) + t;
        ++k;
    }
    first = sim.comm().min(first);
    if (first != none)
        throw io::InputError(fmt::format(
            "{}: its particles differ from the model built from {} (tag {} of particle {}): "
            "written by a different model or tribosph version",
            file.string(), config_file.string(), names[first % 8], first / 8));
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
    // Rank 0 streams the whole checkpoint through its checksum; then each rank reads only its
    // own particles' rows (their ghosts come from their owners).
    on_every_rank(comm, [&] {
        if (comm.is_root()) io::verify_checkpoint(checkpoint_file);
    });
    on_every_rank(comm, [&] {
        check_same_model(io::read_checkpoint_rows(checkpoint_file, {}), checkpoint_file,
                         config_file, s.config);
    });
    check_memory(s.config, comm, true);
    s.sim = std::make_unique<integrate::Simulation>(s.config, comm);
    io::Checkpoint c;
    on_every_rank(comm, [&] { c = io::read_checkpoint_rows(checkpoint_file, owned_rows(*s.sim)); });
    check_same_tags(c.tags, checkpoint_file, config_file, *s.sim);
    try {
        c.simulation.restore(*s.sim);
    } catch (const std::invalid_argument& e) {
        throw io::InputError(fmt::format("{}: {}", checkpoint_file.string(), e.what()));
    }
    s.ledger.restore(c.ledger);
    s.checkpoint_commit = c.tribosph_commit;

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
