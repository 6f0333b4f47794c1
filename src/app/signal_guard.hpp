#pragma once

namespace tribosph::app {

/// While alive, SIGINT and SIGTERM do not kill the process: the first one is recorded, and the
/// run loop, which polls received() after each step, finishes that step, writes a checkpoint,
/// flushes its outputs and exits with 128 + the signal number (130, 143). A second signal ends
/// the process at once with that status (_exit: no files are written, and the last complete
/// checkpoint stays as it was, since checkpoints are written to a temporary and renamed).
/// The previous handlers are restored on destruction. One guard at a time.
class SignalGuard {
  public:
    SignalGuard();
    ~SignalGuard();
    SignalGuard(const SignalGuard&) = delete;
    SignalGuard& operator=(const SignalGuard&) = delete;

    /// The signal received (SIGINT or SIGTERM), or 0.
    int received() const;
};

}  // namespace tribosph::app
