#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace tribosph::app {

/// How much more memory this process may take, and which limit says so.
struct MemoryAvailable {
    double bytes = 0;
    std::string limit;  ///< e.g. "MemAvailable of /proc/meminfo, shared by 2 ranks"
};

/// The least of: MemAvailable (/proc/meminfo), the memory cgroup's limit less its usage (v2
/// memory.max and memory.current, v1 memory.limit_in_bytes and memory.usage_in_bytes, of this
/// process's cgroup and each one above it), both divided among the `local_ranks` processes of
/// the run on this machine; and RLIMIT_AS less the address space this process uses already
/// (VmSize). A limit that cannot be read does not count.
MemoryAvailable memory_available(int local_ranks);

/// The number of ranks of this run on this machine, from the launcher's environment
/// (OMPI_COMM_WORLD_LOCAL_SIZE, MPI_LOCALNRANKS), else 1.
int local_rank_count();

/// MemAvailable of the text of /proc/meminfo in bytes, if it is there.
std::optional<double> meminfo_available(std::string_view meminfo);
/// A cgroup memory file's value in bytes; nullopt for "max" (v2) or v1's "no limit" (a value
/// near 2^63), or text that is not a number.
std::optional<double> cgroup_bytes(std::string_view text);

}  // namespace tribosph::app
