#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace tribosph::config {

/// Reads a TOML configuration file, applies `--set section.key=value` overrides (TOML value
/// syntax) and validates every key. Throws ConfigError on any bad input; reads nothing else.
Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides);

/// Same, from TOML text (`source_name` is used in messages).
Config parse_config(std::string_view toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides);

}  // namespace tribosph::config
