#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tribosph::io {

/// An output of the run could not be written (disk full, file too large, I/O error, ...): exit
/// status 4. The message is "FILE: cannot WHAT: REASON", REASON the system's (strerror).
class OutputError : public std::runtime_error {
  public:
    OutputError(const std::filesystem::path& file, const std::string& what,
                const std::string& reason)
        : std::runtime_error(file.string() + ": cannot " + what + ": " + reason),
          file_(file),
          action_(what),
          reason_(reason) {}

    const std::filesystem::path& file() const { return file_; }
    /// What could not be done ("write dataset /state/x"), and the system's reason.
    const std::string& action() const { return action_; }
    const std::string& reason() const { return reason_; }

  private:
    std::filesystem::path file_;
    std::string action_, reason_;
};

}  // namespace tribosph::io
