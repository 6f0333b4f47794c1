#pragma once

#include <cstdio>
#include <filesystem>

#include "analysis/energy_ledger.hpp"
#include "analysis/observables.hpp"

namespace tribosph::io {

/// Writes timeseries.csv: a header of column names that carry their units, then one row per
/// output step, flushed at once so a crash loses at most the row being written.
class TimeseriesWriter {
  public:
    /// Starts `file` with the header, or with `append` adds rows to the file as it is (restart).
    explicit TimeseriesWriter(const std::filesystem::path& file, bool append = false);
    ~TimeseriesWriter();
    TimeseriesWriter(const TimeseriesWriter&) = delete;
    TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

    /// One row; `sliding` is the drive travel D(t) of the sliding_m column.
    void write(long step, double time, double sliding, const analysis::Observables& o,
               const analysis::EnergyLedger& ledger, std::size_t contacts);

    /// The column names, in order (shared with the reader of `tribosph analyze`).
    static const char* header();

  private:
    std::FILE* file_;
};

}  // namespace tribosph::io
