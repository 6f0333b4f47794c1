#include "io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

namespace tribosph::io {

Progress::Progress(long total_steps, bool quiet)
    : total_(total_steps),
      quiet_(quiet),
      tty_(isatty(fileno(stderr)) != 0),
      start_(Clock::now()),
      last_(start_),
      interval_s_(tty_ ? 0.25 : 5.0) {}

void Progress::update(long step, double time_s, double cof) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_s_ && step < total_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta =
        step > 0 ? elapsed * static_cast<double>(total_ - step) / static_cast<double>(step) : 0.0;
    const std::string line = fmt::format(
        "step {}/{} ({:.1f}%)  t = {:.4g} ns  CoF = {:+.4f}  elapsed {:.0f} s  ETA {:.0f} s", step,
        total_, 100.0 * static_cast<double>(step) / static_cast<double>(total_), time_s * 1e9, cof,
        elapsed, eta);
    if (tty_)
        fmt::print(stderr, "\r\033[K{}", line);
    else
        fmt::print(stderr, "{}\n", line);
    std::fflush(stderr);
}

void Progress::finish() {
    if (!quiet_ && tty_) fmt::print(stderr, "\n");
}

}  // namespace tribosph::io
