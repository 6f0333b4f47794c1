#include "app/run_setup.hpp"

#include "app/memory_check.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "io/file_output.hpp"

namespace tribosph::app {

RunSetup prepare_new_run(const RunOptions& options, const parallel::Communicator& comm) {
    if (options.config.empty() || options.out.empty())
        throw config::ConfigError("run: give CONFIG and --out DIR (or --restart DIR)");
    RunSetup s;
    s.config = config::load_config(options.config, options.overrides);
    s.dir = options.out;
    io::check_output_directory(s.dir, options.force);
    const integrate::RunLength length = integrate::run_length(s.config);
    s.time_step = length.time_step;
    s.steps = length.steps;
    if (s.steps <= 0)
        throw config::ConfigError("run.steps = 0 and drive.velocity_m_s = 0: set run.steps > 0");
    check_memory(s.config, comm, false);
    s.sim = std::make_unique<integrate::Simulation>(s.config, comm);
    return s;
}

}  // namespace tribosph::app
