#pragma once

#include <optional>
#include <string>

#include "analysis/observables.hpp"
#include "app/run_setup.hpp"
#include "io/snapshot_writer.hpp"
#include "io/timeseries_writer.hpp"

namespace tribosph::app {

/// The files of a run directory while it runs: config.toml, timeseries.csv, checkpoint.h5 and
/// the snapshot series. Every file but the time series (appended and flushed row by row) is
/// written whole or not at all. Every rank has one: the root rank writes config.toml, the time
/// series and the snapshot index, every rank its own particles' rows of each checkpoint and
/// snapshot (the calls are collective). A write that fails throws io::OutputError: on the root
/// rank for its files, on every rank for a checkpoint or snapshot.
class RunOutputs {
  public:
    /// Writes nothing yet (start() does).
    explicit RunOutputs(RunSetup& setup);

    /// Writes DIR/config.toml and starts the outputs. A new run removes the run files of an
    /// earlier run in DIR (--force) and writes the row (and snapshot) of step 0, starting the
    /// ledger; a restart cuts timeseries.csv and the snapshot series back to the checkpoint and
    /// appends to them.
    void start();

    /// The outputs due after step `n` (just completed, observed as `o`): a time-series row every
    /// run.output_every steps and at the last step, a snapshot every run.snapshot_every steps, a
    /// checkpoint every run.checkpoint_every steps before the last.
    void after_step(long n, const analysis::Observables& o);

    /// Writes DIR/checkpoint.h5 of the current simulation and ledger.
    void write_checkpoint();

    /// Closes the time series (after the last row).
    void finish();

    /// The step of the whole checkpoint in DIR (the last one written, or the one a restart
    /// started from), if there is one.
    std::optional<long> checkpoint_step() const { return checkpoint_step_; }

  private:
    void write_row(long n, const analysis::Observables& o);

    RunSetup& setup_;
    bool root_;
    std::string config_toml_;
    std::optional<io::TimeseriesWriter> series_;  ///< on the root rank
    std::optional<io::SnapshotWriter> snapshots_;
    std::optional<long> checkpoint_step_;
};

}  // namespace tribosph::app
