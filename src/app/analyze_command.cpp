#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "io/run_summary.hpp"

namespace tribosph::app {

int analyze_command(const std::filesystem::path& dir, const std::vector<std::string>& overrides) {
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
    for (const auto& o : overrides)
        if (o.rfind("analysis.", 0) != 0)
            throw config::ConfigError(fmt::format(
                "--set {}: analyze takes [analysis] keys only (analysis.window_start, "
                "analysis.window_start_um, analysis.min_blocks, analysis.block_correlation_times, "
                "analysis.steady_energy_tolerance, analysis.near_zero_F_nor_fraction); the run's "
                "other keys are in {}",
                o, (dir / "config.toml").string()));
    // The run's [analysis] options (its effective configuration), the defaults without one.
    analysis::AnalysisOptions options;
    if (std::filesystem::is_regular_file(dir / "config.toml"))
        options = config::load_config(dir / "config.toml", overrides).analysis;
    else if (!overrides.empty())
        options = config::parse_config("", "(defaults)", overrides).analysis;
    const auto summary = io::write_summary(dir, io::RunInfo::from_json(old), options);
    std::ifstream written(summary_file);
    fmt::print("{}", std::string(std::istreambuf_iterator<char>(written), {}));
    fmt::print(stderr, "{}\n", io::friction_headline(summary));
    if (const std::string note = io::near_zero_note(summary); !note.empty())
        fmt::print(stderr, "{}\n", note);
    return exit_completed;
}

}  // namespace tribosph::app
