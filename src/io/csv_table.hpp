#pragma once

// Reader for the numeric CSV time series that `tribosph run` writes (SPEC §9 timeseries.csv)
// and `tribosph analyze` reads back.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tribosph::io {

/// A numeric table: one vector per column, in file order.
struct CsvTable {
    std::filesystem::path source;              ///< file it was read from, for error messages
    std::vector<std::string> names;            ///< column names from the header line
    std::vector<std::vector<double>> columns;  ///< columns[c][row], parallel to names

    /// The column called `name`; throws std::runtime_error naming the file and the column if
    /// there is none.
    const std::vector<double>& column(std::string_view name) const;

    /// Whether a column called `name` exists.
    bool has(std::string_view name) const;
};

/// Reads a comma-separated table. The first line that is neither blank nor a comment (first
/// non-space character '#') is the header of column names; every later such line is one row of
/// numbers (decimal or exponent notation, nan and inf accepted), with as many fields as the
/// header. Spaces around fields and a trailing '\r' are ignored. Throws std::runtime_error
/// naming the file (and the line number for a malformed line) if the file cannot be read, has
/// no header, repeats or leaves empty a column name, or has a row of the wrong width or with a
/// field that is not a number.
CsvTable read_csv_table(const std::filesystem::path& path);

}  // namespace tribosph::io
