#pragma once

// Progress of a sweep's running cases on a terminal: one updating line with each running
// case's step, share done and ETA, read from the time series the case writes.

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tribosph::app {

/// The step of the last complete row of a time series (its first column), or -1 if it has no
/// complete data row (or cannot be read). Reads only the end of the file.
long last_series_step(const std::filesystem::path& series);

/// Where one running case stands.
struct CaseProgress {
    std::size_t index = 0;  ///< 0-based case index
    long step = -1;         ///< last step written, -1 if none yet
    long total = 0;         ///< steps of the whole run
    double eta_s = -1;      ///< seconds to its end, -1 if not known yet
};

/// "running: case 3/15 step 1200/2355 (51%) ETA 6 min 10 s; case 4/15 ..." for `cases` of a
/// sweep of `n` cases.
std::string progress_text(const std::vector<CaseProgress>& cases, std::size_t n);

/// Keeps the progress line of the running cases on stderr, when enabled (not quiet, stderr a
/// terminal): `update()` redraws it at most once a second; `clear()` removes it before another
/// line is printed.
class SweepProgress {
  public:
    SweepProgress(std::size_t n_cases, bool enabled);
    /// Case k started (or resumed); `config_toml` is its configuration (for its step count),
    /// `series` its timeseries.csv.
    void started(std::size_t k, const std::string& config_toml, std::filesystem::path series);
    void ended(std::size_t k);
    void update();
    void clear();

  private:
    using Clock = std::chrono::steady_clock;
    struct Running {
        std::filesystem::path series;
        long total = 0;
        Clock::time_point first_seen{};
        long first_step = -1;  ///< the step seen first (a resumed case starts past 0)
    };
    std::size_t n_;
    bool enabled_;
    bool shown_ = false;
    Clock::time_point last_draw_{};
    std::map<std::size_t, Running> running_;
};

}  // namespace tribosph::app
