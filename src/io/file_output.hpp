#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "parallel/communicator.hpp"

namespace tribosph::io {

// Every function here that writes throws io::OutputError (exit status 4) naming the file and the
// system's reason when the system refuses.

/// Replaces `file` whole or not at all: `write` fills FILE.tmp, which is then synced to disk and
/// renamed over `file`; if anything throws, the temporary is removed and `file` is untouched.
/// With several ranks in `comm` (collective: a file they write together, Hdf5File), `write`
/// runs on every rank, then rank 0 syncs and renames the file, and an io::OutputError on any
/// rank is thrown on every rank (write_on_every_rank).
void replace_file_atomically(const std::filesystem::path& file,
                             const std::function<void(const std::filesystem::path& tmp)>& write,
                             const parallel::Communicator& comm = parallel::Communicator::serial());

/// Runs `write` on every rank of `comm` (collective): if it throws io::OutputError on one rank
/// or several, every rank throws the error of the lowest of them, so that the ranks stop
/// together (exit status 4). On one rank it just runs `write`.
void write_on_every_rank(const parallel::Communicator& comm, const std::function<void()>& write);

/// Writes `content` to `file` whole or not at all (FILE.tmp, synced to disk, then renamed over
/// `file`; the temporary is removed if writing fails).
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// Forces a written file's data to disk (fsync), so that a rename after it never exposes a
/// partly written file after a crash.
void sync_file(const std::filesystem::path& file);

/// Creates `dir` and its missing parents.
void create_directories(const std::filesystem::path& dir);

/// Checks that `dir` may receive a run: absent, empty, or `force`; and that it can be written:
/// `dir`, or else the nearest of its parents that exists, is a directory that this process may
/// write into, on a file system mounted read-write. Throws config::ConfigError (exit 2) naming
/// the path and the reason otherwise. Creates nothing.
void check_output_directory(const std::filesystem::path& dir, bool force);

/// The second half of check_output_directory: throws config::ConfigError naming `option`
/// ("--out", "--restart") and the path unless `dir` (or the nearest existing parent) is a
/// writable directory.
void check_writable_place(const std::filesystem::path& dir, const char* option);

}  // namespace tribosph::io
