#include "app/sweep_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "config/config_loader.hpp"
#include "integrate/time_step.hpp"

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;

/// Steps of the run configured by `config_toml` (0 if it does not load).
long steps_of(const std::string& config_toml) {
    try {
        return integrate::run_length(config::parse_config(config_toml, "case configuration", {}))
            .steps;
    } catch (const std::exception&) {
        return 0;
    }
}

std::string duration_text(double s) {
    const long total = std::lround(s);
    if (total < 60) return fmt::format("{} s", total);
    if (total < 3600) return fmt::format("{} min {} s", total / 60, total % 60);
    return fmt::format("{} h {} min", total / 3600, (total % 3600) / 60);
}

}  // namespace

long last_series_step(const fs::path& series) {
    std::ifstream in(series, std::ios::binary | std::ios::ate);
    if (!in) return -1;
    const std::streamoff size = in.tellg();
    const std::streamoff tail = std::min<std::streamoff>(size, 64 * 1024);
    std::string text(static_cast<std::size_t>(tail), '\0');
    in.seekg(size - tail);
    in.read(text.data(), tail);
    // the last complete line: up to the last '\n', from the '\n' before it
    const std::size_t end = text.rfind('\n');
    if (end == std::string::npos || end == 0) return -1;
    const std::size_t before = text.rfind('\n', end - 1);
    if (before == std::string::npos && tail < size) return -1;  // a line longer than the tail
    const std::size_t begin = before == std::string::npos ? 0 : before + 1;
    const std::string line = text.substr(begin, end - begin);
    const std::string first = line.substr(0, line.find(','));
    char* stop = nullptr;
    const long step = std::strtol(first.c_str(), &stop, 10);
    if (first.empty() || stop != first.c_str() + first.size()) return -1;  // the header
    return step;
}

std::string progress_text(const std::vector<CaseProgress>& cases, std::size_t n) {
    std::string text = "running:";
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const CaseProgress& c = cases[k];
        text += fmt::format("{} case {}/{}", k == 0 ? "" : ";", c.index + 1, n);
        if (c.step < 0 || c.total <= 0) {
            text += " starting";
            continue;
        }
        text += fmt::format(" step {}/{} ({:.0f}%)", c.step, c.total,
                            100.0 * static_cast<double>(c.step) / static_cast<double>(c.total));
        if (c.eta_s >= 0) text += " ETA " + duration_text(c.eta_s);
    }
    return text;
}

SweepProgress::SweepProgress(std::size_t n_cases, bool enabled)
    : n_(n_cases), enabled_(enabled && isatty(fileno(stderr)) != 0) {}

void SweepProgress::started(std::size_t k, const std::string& config_toml, fs::path series) {
    if (!enabled_) return;
    running_[k] = Running{std::move(series), steps_of(config_toml), Clock::now(), -1};
}

void SweepProgress::ended(std::size_t k) {
    running_.erase(k);
}

void SweepProgress::update() {
    if (!enabled_ || running_.empty()) return;
    const auto now = Clock::now();
    if (shown_ && now - last_draw_ < std::chrono::seconds(1)) return;
    last_draw_ = now;
    std::vector<CaseProgress> cases;
    for (auto& [k, r] : running_) {
        CaseProgress c{k, last_series_step(r.series), r.total, -1};
        if (c.step >= 0 && (r.first_step < 0 || c.step < r.first_step))  // a rerun rewrites it
            r.first_step = c.step, r.first_seen = now;
        if (r.first_step >= 0 && c.step > r.first_step) {
            const double elapsed = std::chrono::duration<double>(now - r.first_seen).count();
            c.eta_s = elapsed * static_cast<double>(r.total - c.step) /
                      static_cast<double>(c.step - r.first_step);
        }
        cases.push_back(c);
    }
    fmt::print(stderr, "\r\033[K{}", progress_text(cases, n_));
    std::fflush(stderr);
    shown_ = true;
}

void SweepProgress::clear() {
    if (!shown_) return;
    fmt::print(stderr, "\r\033[K");
    shown_ = false;
}

}  // namespace tribosph::app
