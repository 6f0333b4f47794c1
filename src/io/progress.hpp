#pragma once

#include <chrono>
#include <cstdio>

namespace tribosph::io {

/// Progress on stderr: one updating line on a terminal, a plain line every few seconds when
/// stderr is a file or pipe, nothing when quiet. Shows steps, simulated time, CoF and ETA.
class Progress {
  public:
    Progress(long total_steps, bool quiet);
    void update(long step, double time_s, double cof);
    void finish();

  private:
    using Clock = std::chrono::steady_clock;
    long total_;
    bool quiet_, tty_;
    Clock::time_point start_, last_;
    double interval_s_;
};

}  // namespace tribosph::io
