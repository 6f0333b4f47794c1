#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "analysis/energy_ledger.hpp"
#include "app/commands.hpp"
#include "config/config.hpp"
#include "integrate/simulation.hpp"
#include "integrate/time_step.hpp"
#include "io/snapshot_layout.hpp"

namespace tribosph::app {

/// A run ready to start: every input read and checked, nothing written yet (bad input throws
/// config::ConfigError or io::InputError first: exit status 2, nothing touched).
struct RunSetup {
    config::Config config;
    std::filesystem::path dir;  ///< the run directory
    integrate::TimeStep time_step;
    long steps = 0;                              ///< the run ends after this step
    std::unique_ptr<integrate::Simulation> sim;  ///< at step 0, or restored from the checkpoint
    analysis::EnergyLedger ledger;               ///< restored on restart; started by RunOutputs

    // Only for a restart:
    bool restart = false;
    std::string checkpoint_commit;             ///< io::source_commit() of its writer
    std::string series_prefix;                 ///< timeseries.csv up to the checkpoint
    std::vector<io::SnapshotEntry> snapshots;  ///< the snapshot series up to the checkpoint
    std::vector<std::filesystem::path> later_snapshots;  ///< snapshot files after it (removed)
};

/// `tribosph run CONFIG --out DIR`: loads and checks the configuration and the directory and
/// builds the model (this rank's part of it). Every rank reads and checks the same inputs.
RunSetup prepare_new_run(const RunOptions& options, const parallel::Communicator& comm);

/// `tribosph run --restart DIR`: reads DIR/config.toml (with --set overrides) and
/// DIR/checkpoint.h5, checks that they belong together (same particles, same configuration but
/// for the keys of kRestartMayChange, same tags and dt) and that DIR/timeseries.csv reaches the
/// checkpoint, and restores the simulation and the energy ledger.
RunSetup prepare_restart(const RunOptions& options, const parallel::Communicator& comm);

}  // namespace tribosph::app
