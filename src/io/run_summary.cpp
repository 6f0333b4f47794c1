#include "io/run_summary.hpp"

#include <fmt/format.h>

#include "analysis/friction_analysis.hpp"
#include "io/csv_table.hpp"
#include "io/file_output.hpp"

namespace tribosph::io {

nlohmann::json RunInfo::to_json() const {
    return {{"n_particles", n_particles},
            {"steps", steps},
            {"steps_planned", steps_planned},
            {"dt_s", dt_s},
            {"auto_dt_s", auto_dt_s},
            {"courant", courant},
            {"integrator", integrator},
            {"precision", precision},
            {"dt_limited_by", dt_limited_by},
            {"c_max_m_s", c_max_m_s},
            {"a_cg_m", a_cg_m},
            {"layout_x", layout_x},
            {"velocity_m_s", velocity_m_s},
            {"start_travel_m", start_travel_m},
            {"wall_s", wall_s},
            {"loop_wall_s", loop_wall_s},
            {"particle_steps_per_s", particle_steps_per_s},
            {"neighbour_rebuilds", neighbour_rebuilds},
            {"threads", threads},
            {"ranks", ranks},
            {"ghost_particles", ghost_particles},
            {"state", state},
            {"message", message},
            {"tribosph_commit", tribosph_commit},
            {"checkpoint_commit",
             checkpoint_commit.empty() ? nlohmann::json() : nlohmann::json(checkpoint_commit)}};
}

RunInfo RunInfo::from_json(const nlohmann::json& j) {
    RunInfo r;
    r.n_particles = j.value("n_particles", 0L);
    r.steps = j.value("steps", 0L);
    r.steps_planned = j.value("steps_planned", 0L);
    r.dt_s = j.value("dt_s", 0.0);
    r.auto_dt_s = j.value("auto_dt_s", 0.0);
    r.courant = j.value("courant", 0.0);
    r.integrator = j.value("integrator", std::string());
    r.precision = j.value("precision", std::string("double"));
    r.dt_limited_by = j.value("dt_limited_by", std::string());
    r.c_max_m_s = j.value("c_max_m_s", 0.0);
    r.a_cg_m = j.value("a_cg_m", 0.0);
    r.layout_x = j.value("layout_x", std::string("finite"));
    r.velocity_m_s = j.value("velocity_m_s", 0.0);
    r.start_travel_m = j.value("start_travel_m", 0.0);
    r.wall_s = j.value("wall_s", 0.0);
    r.loop_wall_s = j.value("loop_wall_s", 0.0);
    r.particle_steps_per_s = j.value("particle_steps_per_s", 0.0);
    r.neighbour_rebuilds = j.value("neighbour_rebuilds", 0L);
    r.threads = j.value("threads", 1L);
    r.ranks = j.value("ranks", 1L);
    r.ghost_particles = j.value("ghost_particles", 0L);
    r.state = j.value("state", std::string("completed"));
    r.message = j.value("message", std::string());
    r.tribosph_commit = j.value("tribosph_commit", std::string("unknown"));
    if (j.contains("checkpoint_commit") && j["checkpoint_commit"].is_string())
        r.checkpoint_commit = j["checkpoint_commit"].get<std::string>();
    return r;
}

nlohmann::json write_summary(const std::filesystem::path& dir, const RunInfo& info,
                             const analysis::AnalysisOptions& options) {
    const CsvTable table = read_csv_table(dir / "timeseries.csv");
    // The contact columns are optional: a series of an earlier tribosph lacks them.
    const auto optional = [&](const char* name) {
        return table.has(name) ? table.column(name) : std::vector<double>{};
    };
    analysis::FrictionSeries f{table.column("sliding_m"),      table.column("F_fri_N"),
                               table.column("F_nor_N"),        table.column("CoF"),
                               table.column("bottom_vx_m_s"),  optional("contact_area_m2"),
                               optional("contact_pressure_Pa")};
    analysis::EnergySeries e{table.column("E_kin_J"),         table.column("E_int_J"),
                             table.column("E_spring_J"),      table.column("W_drive_J"),
                             table.column("W_dissipation_J"), table.column("W_load_J"),
                             table.column("W_interface_J"),   table.column("Q_viscosity_J")};
    analysis::AnalysisParams params;
    params.a_cg_m = info.a_cg_m;
    if (info.start_travel_m != 0.0) params.steady_start_m = info.start_travel_m + info.a_cg_m;
    params.window_start = options.window_start;
    params.fixed_start_m = options.window_start_um * 1e-6;
    params.min_blocks = static_cast<std::size_t>(options.min_blocks);
    params.block_correlation_times = options.block_correlation_times;
    params.steady_energy_tolerance = options.steady_energy_tolerance;
    params.near_zero_F_nor_fraction = options.near_zero_F_nor_fraction;
    const auto result = analysis::analyze_friction(f, e, params, info.velocity_m_s);
    // The friction measures first, the headline leading; then what ran.
    nlohmann::ordered_json summary = analysis::to_json(result);
    const nlohmann::json run = info.to_json();
    for (const auto& [key, value] : run.items()) summary[key] = value;
    const std::string text = summary.dump(2);
    write_file_atomically(dir / "summary.json", text + "\n");
    return nlohmann::json::parse(text);
}

namespace {

/// The number at `key` in fmt's {:.4g}, or "n/a".
std::string value_text(const nlohmann::json& summary, const char* key) {
    return summary.contains(key) && summary[key].is_number()
               ? fmt::format("{:.4g}", summary[key].get<double>())
               : std::string("n/a");
}

}  // namespace

std::string friction_headline(const nlohmann::json& summary) {
    return fmt::format("ratio of means {} ± {}, drive CoF {} ± {} ({} blocks)",
                       value_text(summary, "ratio_of_means_cof"),
                       value_text(summary, "ratio_of_means_cof_ci95"),
                       value_text(summary, "drive_cof"), value_text(summary, "drive_cof_ci95"),
                       summary.value("blocks", 0));
}

std::string near_zero_note(const nlohmann::json& summary) {
    if (!summary.value("F_nor_near_zero", false)) return "";
    return fmt::format(
        "note: F_nor falls to {} N in the window (its mean {} N): the CoF signal (15) passes near "
        "its pole there and its mean, mean_cof = {}, is carried by a few spikes; it has no "
        "interval. Quote the ratio of means or the drive CoF.",
        value_text(summary, "F_nor_min_N"), value_text(summary, "mean_F_nor_N"),
        value_text(summary, "mean_cof"));
}

}  // namespace tribosph::io
