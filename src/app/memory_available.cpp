#include "app/memory_available.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The value of the line "KEY: N kB" of a /proc file, in bytes.
std::optional<double> kib_field(std::string_view text, std::string_view key) {
    const auto at = text.find(key);
    if (at == std::string_view::npos) return std::nullopt;
    auto pos = text.find_first_of("0123456789", at + key.size());
    if (pos == std::string_view::npos) return std::nullopt;
    unsigned long long kib = 0;
    const auto [ptr, ec] = std::from_chars(text.data() + pos, text.data() + text.size(), kib);
    if (ec != std::errc()) return std::nullopt;
    return 1024.0 * static_cast<double>(kib);
}

/// The smallest limit less usage of the memory cgroup `path` (relative to `root`, the mount of
/// the hierarchy) and its ancestors.
std::optional<double> cgroup_room(const fs::path& root, fs::path path, const char* limit_file,
                                  const char* usage_file) {
    std::optional<double> room;
    while (true) {
        const fs::path dir = root / path.relative_path();
        const auto limit = cgroup_bytes(read_text(dir / limit_file));
        const auto usage = cgroup_bytes(read_text(dir / usage_file));
        if (limit) {
            const double r = *limit - usage.value_or(0.0);
            room = room ? std::min(*room, r) : r;
        }
        if (!path.has_relative_path()) return room;
        path = path.parent_path();
    }
}

/// The room left by this process's memory cgroup (v2, else v1), from /proc/self/cgroup.
std::optional<double> cgroup_room() {
    std::istringstream lines(read_text("/proc/self/cgroup"));
    std::optional<double> v1, v2;
    for (std::string line; std::getline(lines, line);) {
        // "ID:CONTROLLERS:PATH"; v2 has ID 0 and no controllers.
        const auto a = line.find(':'), b = line.find(':', a + 1);
        if (a == std::string::npos || b == std::string::npos) continue;
        const std::string controllers = line.substr(a + 1, b - a - 1);
        const fs::path path = line.substr(b + 1);
        if (controllers.empty())
            v2 = cgroup_room("/sys/fs/cgroup", path, "memory.max", "memory.current");
        else if ((',' + controllers + ',').find(",memory,") != std::string::npos)
            v1 = cgroup_room("/sys/fs/cgroup/memory", path, "memory.limit_in_bytes",
                             "memory.usage_in_bytes");
    }
    return v2 ? v2 : v1;
}

}  // namespace

std::optional<double> meminfo_available(std::string_view meminfo) {
    return kib_field(meminfo, "MemAvailable:");
}

std::optional<double> cgroup_bytes(std::string_view text) {
    unsigned long long value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr == text.data()) return std::nullopt;
    if (value >= (1ULL << 62)) return std::nullopt;  // v1 says "no limit" by about 2^63
    return static_cast<double>(value);
}

int local_rank_count() {
    for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
        if (const char* v = std::getenv(name))
            if (const int n = std::atoi(v); n > 0) return n;
    return 1;
}

MemoryAvailable memory_available(int local_ranks) {
    MemoryAvailable best{0, ""};
    bool found = false;
    const auto consider = [&](double bytes, std::string limit) {
        if (!found || bytes < best.bytes) best = {bytes, std::move(limit)};
        found = true;
    };
    const std::string shared =
        local_ranks > 1 ? fmt::format(", shared by the {} ranks on this machine", local_ranks) : "";
    if (const auto avail = meminfo_available(read_text("/proc/meminfo")))
        consider(*avail / local_ranks, "MemAvailable of /proc/meminfo" + shared);
    if (const auto room = cgroup_room())
        consider(std::max(*room, 0.0) / local_ranks, "the memory cgroup's limit" + shared);
    struct rlimit as {};
    if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
        const double used = kib_field(read_text("/proc/self/status"), "VmSize:").value_or(0.0);
        consider(std::max(static_cast<double>(as.rlim_cur) - used, 0.0),
                 fmt::format("RLIMIT_AS (ulimit -v) of {:.3g} GiB, less the {:.3g} GiB of "
                             "address space in use",
                             static_cast<double>(as.rlim_cur) / (1 << 30), used / (1 << 30)));
    }
    if (!found) best = {std::numeric_limits<double>::infinity(), "no limit could be read"};
    return best;
}

}  // namespace tribosph::app
