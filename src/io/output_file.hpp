#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace tribosph::io {

/// A file written with checked POSIX calls and no buffer of its own: each write() hands all of
/// its data to the system at once or throws io::OutputError naming the file and the system's
/// reason (e.g. "No space left on device"). Every operation passes io::injected_write_fault.
class OutputFile {
  public:
    enum class Mode { truncate, append };

    /// Opens `file` for writing (created if absent): emptied, or appended to.
    OutputFile(std::filesystem::path file, Mode mode);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    /// Writes all of `data` (`what` says what it is in an error: "write the row of step 12").
    /// If that fails, the file is cut back to where it was (best effort: a crash, or a failing
    /// truncate, may leave part of the data at its end).
    void write(std::string_view data, const std::string& what);
    /// Closes the file, checked (data the system could not store may be reported only here).
    void close();

  private:
    std::filesystem::path file_;
    int fd_ = -1;
    std::uint64_t size_ = 0;
};

}  // namespace tribosph::io
