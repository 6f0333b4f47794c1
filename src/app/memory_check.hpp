#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "config/config.hpp"
#include "parallel/communicator.hpp"

namespace tribosph::app {

/// The memory pre-flight of `tribosph run`, before the model is built: throws
/// config::ConfigError (exit status 2) if the run's memory estimate per rank (app/
/// memory_estimate.hpp) exceeds what this process may use (app/memory_available.hpp), saying
/// what is needed, what is available and how many ranks of this size would fit, unless
/// run.skip_memory_check. Collective: the ranks agree on the verdict.
void check_memory(const config::Config& config, const parallel::Communicator& comm, bool restart);

/// The estimate on `ranks` ranks and what this process may use, for `tribosph model`: lines of
/// its table, and the same as JSON fields.
std::string memory_table(const config::Config& config, int ranks);
nlohmann::json memory_json(const config::Config& config, int ranks);

}  // namespace tribosph::app
