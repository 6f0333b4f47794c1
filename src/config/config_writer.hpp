#pragma once

#include <string>

#include "config/config.hpp"

namespace tribosph::config {

/// The effective configuration as TOML, every key present, with its unit and meaning as a
/// comment. Reading it back gives the same Config.
std::string to_toml(const Config& config);

/// A Markdown table of every key: section, key, unit, default, meaning.
std::string reference_markdown();

}  // namespace tribosph::config
