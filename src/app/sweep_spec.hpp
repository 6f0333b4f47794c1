#pragma once

// The sweep file of `tribosph sweep SWEEP.toml --out DIR` and its expansion into cases.
//
// Format (TOML):
//
//     base = "reference-16k.toml"          # case configuration, path relative to the sweep file
//     [set]                                 # optional: overrides applied to every case
//     "run.sliding_um" = 17.1
//     [grid]                                # Cartesian product over these keys (arrays of values)
//     "interface.kz_over_kx" = [1.0, 0.5, 0.1]
//     "load.normal_load_uN" = [0.05, 0.1, 0.2]
//     [tie]                                 # optional: key = swept key it always equals
//     "interface.ky_over_kx" = "interface.kz_over_kx"
//
// or, instead of [grid], an explicit list of cases, each a table of keys (a [[case]] may be
// empty: the base configuration with [set]):
//
//     [[case]]
//     "interface.kx_over_K" = 1.0
//     [[case]]
//     "interface.kx_over_K" = 0.1
//     "run.dt_ps" = 285.0
//
// or both: every [[case]] with every point of the [grid] (the list varying slowest; a key may be
// in only one of them).
//
// Keys are configuration keys "section.key" (quoted, or as nested tables: [grid.load]
// normal_load_uN = [...] is the same key). Values are TOML values of any type ("auto", arrays,
// ...), passed to `tribosph run` as `--set section.key=value`. The grid's first key varies
// slowest (nested loops in file order). A key may be in only one of [set], the swept keys and
// [tie]; a tie names a swept key, and with [[case]] every case must set it.
//
// Case k of n runs in the directory `case-00k_<short>=<value>_...` (index zero-padded to at
// least 3 digits; short = last component of each swept key, tied keys left out; string values
// unquoted; every run of characters other than [A-Za-z0-9._=+-] becomes '_').

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tribosph::app {

/// One `key = value` of the sweep file, as a `--set` override of a case.
struct SweepAssignment {
    std::string key;    ///< configuration key "section.key"
    std::string value;  ///< TOML value text, e.g. `0.5`, `"auto"`, `[17.1, 17.1, 8.55]`
    std::string label;  ///< the value for names and tables: a string unquoted, else `value`
    std::string where;  ///< "FILE:LINE" of the value in the sweep file

    /// The `--set` argument: `key=value`.
    std::string override_arg() const { return key + "=" + value; }
};

/// One case of the sweep.
struct SweepCase {
    std::size_t index = 0;                ///< 1-based position in the sweep
    std::string name;                     ///< its directory name under the sweep directory
    std::vector<SweepAssignment> values;  ///< swept values, then tied ones
};

/// A parsed and expanded sweep file.
struct SweepSpec {
    std::filesystem::path file;           ///< the sweep file (as given)
    std::filesystem::path base;           ///< the case configuration, absolute
    std::string base_where;               ///< "FILE:LINE" of `base` in the sweep file
    std::string resolved_toml;            ///< the sweep file's text with `base` made absolute
    std::vector<SweepAssignment> set;     ///< [set]: every case
    std::vector<std::string> swept_keys;  ///< keys that vary: swept in file order, then tied
    std::vector<SweepCase> cases;

    /// The `--set` arguments of case `c`: [set], then its values.
    std::vector<std::string> overrides(const SweepCase& c) const;
};

/// Parses and expands sweep-file text; `file` names it in messages and anchors `base`. Reads
/// no file. Throws config::ConfigError naming the file, line and key on a malformed spec.
SweepSpec parse_sweep(std::string_view text, const std::filesystem::path& file);

/// Reads and parses a sweep file (parse_sweep).
SweepSpec load_sweep(const std::filesystem::path& file);

/// Loads the base configuration with [set] and then every case's configuration with its
/// overrides (config::load_config), before anything runs. Throws config::ConfigError naming
/// the sweep file's line of the offending value (or the base file's line) and the case.
/// Returns each case's effective configuration as `tribosph run` writes it to config.toml.
std::vector<std::string> validate_sweep(const SweepSpec& spec);

/// The directory name of case `index` (1-based) of `count` with swept `values` (see above).
std::string case_dir_name(std::size_t index, std::size_t count,
                          const std::vector<SweepAssignment>& values);

}  // namespace tribosph::app
