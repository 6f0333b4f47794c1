#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace tribosph::io {

/// Replaces `file` whole or not at all: `write` fills FILE.tmp, which is then synced to disk and
/// renamed over `file`; if anything throws, the temporary is removed and `file` is untouched.
void replace_file_atomically(const std::filesystem::path& file,
                             const std::function<void(const std::filesystem::path& tmp)>& write);

/// Writes `content` to `file` whole or not at all (FILE.tmp, synced to disk, then renamed over
/// `file`; the temporary is removed if writing fails).
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// Forces a written file's data to disk (fsync), so that a rename after it never exposes a
/// partly written file after a crash. Throws std::runtime_error naming the file on failure.
void sync_file(const std::filesystem::path& file);

/// Checks that `dir` may receive a run: absent, empty, or `force`. Throws config::ConfigError
/// (exit 2, nothing touched) otherwise. Does not create anything.
void check_output_directory(const std::filesystem::path& dir, bool force);

}  // namespace tribosph::io
