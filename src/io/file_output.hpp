#pragma once

#include <filesystem>
#include <string>

namespace tribosph::io {

/// Writes `content` to `file` whole or not at all (temporary file, then rename).
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// Checks that `dir` may receive a run: absent, empty, or `force`. Throws config::ConfigError
/// (exit 2, nothing touched) otherwise. Does not create anything.
void check_output_directory(const std::filesystem::path& dir, bool force);

}  // namespace tribosph::io
