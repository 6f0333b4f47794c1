#include "io/file_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "config/config_error.hpp"
#include "io/output_error.hpp"
#include "io/output_file.hpp"
#include "io/write_fault.hpp"

namespace tribosph::io {

namespace fs = std::filesystem;

void replace_file_atomically(const fs::path& file,
                             const std::function<void(const fs::path& tmp)>& write,
                             const parallel::Communicator& comm) {
    const fs::path tmp = file.string() + ".tmp";
    try {
        write_on_every_rank(comm, [&] { write(tmp); });
        // (With MPI-IO the file is synced by every rank as it is closed, MPI_File_close; rank
        // 0's fsync then finds nothing left to write.)
        write_on_every_rank(comm, [&] {
            if (!comm.is_root()) return;
            sync_file(tmp);
            int err = injected_write_fault(file, "rename");
            if (err == 0 && std::rename(tmp.c_str(), file.c_str()) != 0) err = errno;
            if (err != 0)
                throw OutputError(file, fmt::format("replace it by {}", tmp.string()),
                                  std::strerror(err));
        });
    } catch (...) {
        std::error_code ec;
        if (comm.is_root()) fs::remove(tmp, ec);
        throw;
    }
}

void write_on_every_rank(const parallel::Communicator& comm, const std::function<void()>& write) {
    if (comm.size() == 1) return write();
    std::string error;  // file, action and reason, separated by NULs
    bool failed = false;
    try {
        write();
    } catch (const OutputError& e) {
        error = e.file().string() + '\0' + e.action() + '\0' + e.reason();
        failed = true;
    }
    const int last = comm.size() - 1;
    const int first = last - comm.max(failed ? last - comm.rank() : -1);
    if (first > last) return;
    const std::string parts = comm.broadcast_from(error, comm.rank() == first);
    const auto a = parts.find('\0'), b = parts.find('\0', a + 1);
    throw OutputError(parts.substr(0, a), parts.substr(a + 1, b - a - 1), parts.substr(b + 1));
}

void write_file_atomically(const fs::path& file, const std::string& content) {
    replace_file_atomically(file, [&](const fs::path& tmp) {
        OutputFile out(tmp, OutputFile::Mode::truncate);
        out.write(content, "write");
        out.close();
    });
}

void sync_file(const fs::path& file) {
    int err = injected_write_fault(file, "fsync");
    const int fd = err ? -1 : ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) err = err ? err : errno;
    if (fd >= 0) ::close(fd);
    if (err != 0) throw OutputError(file, "sync it to disk", std::strerror(err));
}

void create_directories(const fs::path& dir) {
    std::error_code ec;
    if (const int injected = injected_write_fault(dir, "mkdir"))
        ec = std::error_code(injected, std::generic_category());
    else
        fs::create_directories(dir, ec);
    if (ec) throw OutputError(dir, "create the directory", ec.message());
}

void check_writable_place(const fs::path& dir, const char* option) {
    // The nearest path of dir and its parents that exists: the one a new directory would go in.
    fs::path place = dir.empty() ? fs::path(".") : dir;
    std::error_code ec;
    while (!fs::exists(fs::symlink_status(place, ec)) && place.has_relative_path() &&
           place.has_parent_path() && place.parent_path() != place)
        place = place.parent_path();
    const auto refuse = [&](const std::string& reason) {
        throw config::ConfigError(fmt::format("{} {}: {}{}", option, dir.string(),
                                              place == dir ? "" : place.string() + ": ", reason));
    };
    if (!fs::exists(place, ec)) place = ".";  // a relative path none of whose parts exists
    if (!fs::is_directory(place, ec))
        refuse(place == dir ? "exists and is not a directory" : "not a directory");
    // access() also says EROFS for a file system mounted read-only (also for root).
    if (::access(place.c_str(), W_OK | X_OK) != 0) {
        const int err = errno;
        refuse(fmt::format("cannot write there: {}", std::strerror(err)));
    }
}

void check_output_directory(const fs::path& dir, bool force) {
    std::error_code ec;
    if (fs::exists(dir, ec) && fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !force)
        throw config::ConfigError(fmt::format(
            "--out {}: directory is not empty; choose another or pass --force to overwrite its run "
            "files",
            dir.string()));
    check_writable_place(dir, "--out");
}

}  // namespace tribosph::io
