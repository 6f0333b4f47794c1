#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/output_error.hpp"
#include "io/write_fault.hpp"

namespace tribosph::io {

OutputFile::OutputFile(std::filesystem::path file, Mode mode) : file_(std::move(file)) {
    const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::append ? O_APPEND : O_TRUNC);
    fd_ = ::open(file_.c_str(), flags, 0644);
    struct stat st {};
    if (fd_ < 0 || ::fstat(fd_, &st) != 0) {
        const int err = errno;
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        throw OutputError(file_, "open it for writing", std::strerror(err));
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::string_view data, const std::string& what) {
    if (const int err = injected_write_fault(file_, "write"))
        throw OutputError(file_, what, std::strerror(err));
    const std::uint64_t start = size_;
    while (!data.empty()) {
        const ssize_t n = ::write(fd_, data.data(), data.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            // (A write that stores nothing without an error would loop for ever: ENOSPC, as
            // POSIX has it for a device with no room.)
            const int err = n < 0 ? errno : ENOSPC;
            if (::ftruncate(fd_, static_cast<off_t>(start)) == 0) size_ = start;
            throw OutputError(file_, what, std::strerror(err));
        }
        data.remove_prefix(static_cast<std::size_t>(n));
        size_ += static_cast<std::uint64_t>(n);
    }
}

void OutputFile::close() {
    if (fd_ < 0) return;
    const int injected = injected_write_fault(file_, "close");
    const int closed = ::close(fd_);
    const int err = injected ? injected : closed != 0 ? errno : 0;
    fd_ = -1;
    if (err != 0)
        throw OutputError(file_, "close it (its data may not have been stored)",
                          std::strerror(err));
}

}  // namespace tribosph::io
