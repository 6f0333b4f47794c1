#pragma once

// DIR/sweep.csv of `tribosph sweep`: one row per case.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/sweep_spec.hpp"

namespace tribosph::app {

/// The sweep table as CSV text (RFC 4180 quoting): columns `case` (1-based index), `dir` (the
/// case's directory name), every swept key of `spec` (full dotted name; strings unquoted), then
/// every key whose value is a number, a boolean, a string or null in any of `summaries`
/// (summaries[k] is case k's summary.json, null if it has none), sorted. Missing and null
/// values are empty cells.
std::string sweep_table_csv(const SweepSpec& spec, const std::vector<nlohmann::json>& summaries);

}  // namespace tribosph::app
