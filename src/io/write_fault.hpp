#pragma once

#include <filesystem>
#include <string_view>

namespace tribosph::io {

/// The failure tests' hook (docs/checkpoints.md: What survives a failure). With the environment
/// variable TRIBOSPH_FAIL_WRITE = "NAME:OPERATION" or "NAME:OPERATION#K", the K-th (default: the
/// first) checked output operation OPERATION on a file named NAME (its last path component) fails
/// as if the system had answered ENOSPC; every other operation, and every operation when the
/// variable is unset, goes ahead. OPERATION is what the caller passes: "write" (one write of
/// data: a time-series row, the whole of a small file), "fsync", "rename" (NAME the file
/// replaced), "mkdir", and for HDF5 files "create", "close" or the path of the group, dataset
/// or attribute written ("/rates/du_visc", "/ledger@work_drive_J").
///
/// Returns the errno to fail with (ENOSPC), or 0 to go ahead. Counts the matching operations of
/// this process; not thread-safe (outputs are written by one thread).
int injected_write_fault(const std::filesystem::path& file, std::string_view operation);

}  // namespace tribosph::io
