#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/memory_check.hpp"
#include "app/model_report.hpp"
#include "config/config_loader.hpp"

namespace tribosph::app {

int model_command(const ModelOptions& options) {
    const auto config = config::load_config(options.config, options.overrides);
    const auto cg = model::build_cg_model(config.material, config.model, config.sph);
    const auto ts = integrate::choose_time_step(config, cg);
    if (options.json) {
        auto j = model_json(cg, ts);
        j.update(memory_json(config, options.ranks));
        fmt::print("{}\n", j.dump(2));
    } else {
        fmt::print("{}{}", model_table(cg, ts), memory_table(config, options.ranks));
    }
    return exit_completed;
}

}  // namespace tribosph::app
