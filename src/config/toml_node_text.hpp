#pragma once

// How configuration messages name a TOML node: where it stands and what it holds.

#include <toml++/toml.h>

#include <string>

namespace tribosph::config {

/// "FILE:LINE" of a node (its source path, or "<config>").
std::string where(const toml::node& node);

/// A value as TOML on one line, for messages. Arrays and tables are put together here, element
/// by element: toml++ 3.3.0's formatter takes log10 of every number of an array to plan its line
/// breaks, undefined behaviour for inf and nan (found by scripts/fuzz-config.sh).
std::string show(const toml::node& node);

/// The value of a number node. toml++'s value<double>() refuses integers that a double cannot
/// hold exactly (e.g. -9223372036854775808); those are rounded like any other decimal input.
double number_value(const toml::node& node);

}  // namespace tribosph::config
