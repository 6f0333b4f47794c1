#include "io/file_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "config/config_error.hpp"

namespace tribosph::io {

void replace_file_atomically(const std::filesystem::path& file,
                             const std::function<void(const std::filesystem::path& tmp)>& write) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    try {
        write(tmp);
        sync_file(tmp);
        std::filesystem::rename(tmp, file);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
}

void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
    replace_file_atomically(file, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << content;
        out.flush();
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
    });
}

void sync_file(const std::filesystem::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    const bool ok = fd >= 0 && ::fsync(fd) == 0;
    if (fd >= 0) ::close(fd);
    if (!ok) throw std::runtime_error("cannot sync " + file.string() + " to disk");
}

void check_output_directory(const std::filesystem::path& dir, bool force) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(dir, ec)) return;
    if (!fs::is_directory(dir, ec))
        throw config::ConfigError(
            fmt::format("--out {}: exists and is not a directory", dir.string()));
    if (!fs::is_empty(dir, ec) && !force)
        throw config::ConfigError(fmt::format(
            "--out {}: directory is not empty; choose another or pass --force to overwrite its run "
            "files",
            dir.string()));
}

}  // namespace tribosph::io
