#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/analysis_options.hpp"

namespace tribosph::io {

/// Facts about a run that the time series does not hold (SPEC §9 summary.json).
struct RunInfo {
    long n_particles = 0;
    long steps = 0;  ///< steps completed
    long steps_planned = 0;
    std::string integrator;  ///< run.integrator
    std::string precision;   ///< run.precision of the pair passes
    double dt_s = 0, auto_dt_s = 0, courant = 0;
    std::string dt_limited_by;  ///< what the Courant number is measured against
    double c_max_m_s = 0;       ///< the fastest (longitudinal) wave speed
    double a_cg_m = 0;
    std::string layout_x = "finite";  ///< model::layout_name of the run's model
    double velocity_m_s = 0;
    double start_travel_m = 0;  ///< drive travel at the end of the start (the ramp)
    double wall_s = 0;          ///< the run: its first outputs, the steps and the last checkpoint
    double loop_wall_s = 0;     ///< the step loop alone (what a step costs, benchmarks)
    double particle_steps_per_s = 0;
    long neighbour_rebuilds = 0;
    long threads = 1;                 ///< OpenMP threads per rank
    long ranks = 1;                   ///< MPI ranks
    long ghost_particles = 0;         ///< ghost copies over all ranks at the end (0 on one rank)
    std::string state = "completed";  ///< "completed", "unstable", "interrupted"
    std::string message;              ///< why a run stopped early
    std::string tribosph_commit;      ///< io::source_commit() of the binary that ran it
    /// a restart: io::source_commit() of the checkpoint's writer (empty: a run started anew)
    std::string checkpoint_commit;

    nlohmann::json to_json() const;
    static RunInfo from_json(const nlohmann::json& j);
};

/// Analyses DIR/timeseries.csv (SPEC §6) as `options` say ([analysis]), merges the result with
/// `info` and writes DIR/summary.json whole (temporary file + rename). Returns what it wrote.
nlohmann::json write_summary(const std::filesystem::path& dir, const RunInfo& info,
                             const analysis::AnalysisOptions& options);

/// The headline of a summary in one line: "ratio of means R ± r, drive CoF D ± d (B blocks)",
/// "± n/a" for an interval that is null.
std::string friction_headline(const nlohmann::json& summary);

/// Where the summary's F_nor_near_zero is set, the line that says what it means for mean_cof;
/// empty otherwise.
std::string near_zero_note(const nlohmann::json& summary);

}  // namespace tribosph::io
