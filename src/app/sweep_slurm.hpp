#pragma once

// Sweeps on a cluster (docs/sweeps.md "On a cluster"): the Slurm job-array script of a sweep
// directory, one case per array task.

#include <filesystem>
#include <string>

#include "app/commands.hpp"

namespace tribosph::app {

/// The text of OUT/slurm-array.sh for `cases` cases of the sweep directory `out` (absolute),
/// run by the executable `binary`: an array 1-`cases`, one task and `cpus_per_task` threads
/// each, whose task k runs `binary sweep OUT/sweep.toml --out OUT --case k --quiet` (the case's
/// resume rules: a completed case does nothing, an interrupted one continues from its
/// checkpoint).
std::string slurm_array_script(const std::filesystem::path& binary,
                               const std::filesystem::path& out, std::size_t cases,
                               const SlurmOptions& options);

}  // namespace tribosph::app
