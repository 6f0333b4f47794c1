#include "app/sweep_slurm.hpp"

#include <fmt/format.h>

namespace tribosph::app {
namespace {

/// `s` as one single-quoted shell word.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

std::string slurm_array_script(const std::filesystem::path& binary,
                               const std::filesystem::path& out, std::size_t cases,
                               const SlurmOptions& o) {
    std::string s = "#!/bin/bash\n";
    s += fmt::format(
        "# The job array of the tribosph sweep in {0}: one case per array task. A task whose "
        "case\n# completed does nothing; an interrupted one continues from its checkpoint. "
        "Submit with\n#   sbatch {0}/slurm-array.sh\n# and when the tasks have ended "
        "write the table with\n#   {1} sweep --collect {0}\n",
        out.string(), binary.string());
    s += "#SBATCH --job-name=tribosph-sweep\n";
    s += fmt::format("#SBATCH --array=1-{}\n", cases);
    s += "#SBATCH --ntasks=1\n";
    s += fmt::format("#SBATCH --cpus-per-task={}\n", o.cpus_per_task);
    if (!o.time.empty()) s += fmt::format("#SBATCH --time={}\n", o.time);
    if (!o.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", o.partition);
    if (!o.account.empty()) s += fmt::format("#SBATCH --account={}\n", o.account);
    s += fmt::format("#SBATCH --output={}/slurm-%A_%a.out\n", out.string());
    s += "set -euo pipefail\n";
    s += fmt::format("export OMP_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-{}}}\"\n", o.cpus_per_task);
    s += fmt::format("exec {} sweep {} --out {} --case \"${{SLURM_ARRAY_TASK_ID}}\" --quiet\n",
                     quoted(binary.string()), quoted((out / "sweep.toml").string()),
                     quoted(out.string()));
    return s;
}

}  // namespace tribosph::app
