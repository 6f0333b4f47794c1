#pragma once

#include <filesystem>
#include <vector>

#include "io/snapshot_layout.hpp"

namespace tribosph::integrate {
class Simulation;
}

namespace tribosph::io {

/// Particle snapshots for ParaView (docs/outputs.md: Snapshots): DIR/snapshots/snapshot_STEP.h5 for
/// each snapshot (STEP zero-padded to 6 digits; the arrays of io/snapshot_layout.hpp, root
/// attributes `step`, `time_s`, `n_particles`) and DIR/snapshots/snapshots.xdmf describing the
/// whole series, rewritten after each snapshot. Every file is written whole or not at all
/// (temporary + rename).
class SnapshotWriter {
  public:
    /// Writes into `dir` (created at the first snapshot), continuing the series `existing`
    /// (see scan()).
    explicit SnapshotWriter(std::filesystem::path dir, std::vector<SnapshotEntry> existing = {});

    /// Writes the snapshot of `sim`'s current state, every rank its own particles (collective),
    /// and rewrites the XDMF file (the root rank).
    void write(const integrate::Simulation& sim);

    /// Rewrites the XDMF file from the entries (after a restart has dropped later snapshots).
    void write_index() const;

    const std::vector<SnapshotEntry>& entries() const { return entries_; }

    /// The file name of the snapshot of step `step`.
    static std::string file_name(long step);

    /// The snapshots in `dir` (sorted by step) up to `last_step`, read back from their files for
    /// a restart; the files of later steps go to `later`. An absent `dir` has none. Throws
    /// io::InputError naming a snapshot file that cannot be read.
    static std::vector<SnapshotEntry> scan(const std::filesystem::path& dir, long last_step,
                                           std::vector<std::filesystem::path>& later);

    /// Removes the files a snapshot series writes in `dir` (a run started with --force).
    static void remove_series(const std::filesystem::path& dir);

  private:
    std::filesystem::path dir_;
    std::vector<SnapshotEntry> entries_;
};

}  // namespace tribosph::io
