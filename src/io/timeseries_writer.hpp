#pragma once

#include <filesystem>

#include "analysis/energy_ledger.hpp"
#include "analysis/observables.hpp"
#include "io/output_file.hpp"

namespace tribosph::io {

/// Writes timeseries.csv: a header of column names that carry their units, then one row per
/// output step, handed to the system at once (one checked write per row), so a crash loses at
/// most the row being written. A row that cannot be written throws io::OutputError (and is cut
/// off again, best effort).
class TimeseriesWriter {
  public:
    /// Starts `file` with the header, or with `append` adds rows to the file as it is (restart).
    /// The real contact area is the contact particles times `cell_area` (the slider's a_CG²),
    /// its mean pressure the normal load `load` [N] over it.
    TimeseriesWriter(const std::filesystem::path& file, bool append, double cell_area, double load);

    /// One row; `sliding` is the drive travel D(t) of the sliding_m column.
    void write(long step, double time, double sliding, const analysis::Observables& o,
               const analysis::EnergyLedger& ledger, std::size_t contacts);
    /// Closes the file, checked (the rows are then all with the system).
    void close() { file_.close(); }

    /// The column names, in order (shared with the reader of `tribosph analyze`).
    static const char* header();

  private:
    OutputFile file_;
    double cell_area_, load_;
    std::size_t columns_;  ///< written of each row: all, or an earlier series' (restart)
};

}  // namespace tribosph::io
