#include <fmt/format.h>

#include <fstream>

#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "io/run_summary.hpp"

namespace tribosph::app {

int analyze_command(const std::filesystem::path& dir) {
    const auto summary_file = dir / "summary.json";
    std::ifstream in(summary_file);
    if (!in)
        throw config::ConfigError(fmt::format("{}: cannot read (is {} a run directory?)",
                                              summary_file.string(), dir.string()));
    if (!std::filesystem::is_regular_file(dir / "timeseries.csv"))
        throw config::ConfigError(fmt::format("{}: missing (is {} a run directory?)",
                                              (dir / "timeseries.csv").string(), dir.string()));
    nlohmann::json old;
    try {
        old = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw config::ConfigError(
            fmt::format("{}: not valid JSON: {}", summary_file.string(), e.what()));
    }
    const auto summary = io::write_summary(dir, io::RunInfo::from_json(old));
    fmt::print("{}\n", summary.dump(2));
    return exit_completed;
}

}  // namespace tribosph::app
