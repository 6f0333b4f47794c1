#pragma once

#include <string>
#include <vector>

#include "config/config.hpp"

namespace tribosph::app {

/// Keys that may differ between the configuration a checkpoint was written with and the one a
/// restart continues with: the run length, the output cadences, the thread count, the
/// warning and instability bounds, the memory check, how the model is cut over the ranks and
/// how the series is analysed.
/// None of them changes the computed trajectory but run.precision, which changes the pair
/// passes' arithmetic only (a double checkpoint continues in mixed precision and back).
inline const char* const kRestartMayChange[] = {"run.steps",
                                                "run.sliding_um",
                                                "run.output_every",
                                                "run.checkpoint_every",
                                                "run.snapshot_every",
                                                "run.threads",
                                                "run.courant_warn",
                                                "run.max_speed_m_s",
                                                "run.max_displacement_a_cg",
                                                "run.max_density_ratio",
                                                "run.max_flight_a_cg",
                                                "run.precision",
                                                "run.max_energy_error",
                                                "parallel.decomposition",
                                                "run.skip_memory_check",
                                                "analysis.window_start",
                                                "analysis.window_start_um",
                                                "analysis.min_blocks",
                                                "analysis.block_correlation_times",
                                                "analysis.steady_energy_tolerance"};

/// The keys (other than kRestartMayChange) whose values differ between `saved` and `now`, one
/// "section.key = SAVED (checkpoint) vs NOW" per key, in file order. Empty if they match.
std::vector<std::string> restart_config_differences(const config::Config& saved,
                                                    const config::Config& now);

}  // namespace tribosph::app
