#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/memory_check.hpp"
#include "app/model_report.hpp"
#include "config/config_loader.hpp"

namespace tribosph::app {

int model_command(const ModelOptions& options) {
    const auto config = config::load_config(options.config, options.overrides);
    const auto cg = model::build_cg_model(config);
    const auto ts = integrate::choose_time_step(config, cg);
    const std::array<std::string, 2> materials = {model::material_label(config.substrate),
                                                  model::material_label(config.slider)};
    if (options.json) {
        auto j = model_json(cg, ts, materials);
        j.update(memory_json(config, options.ranks));
        fmt::print("{}\n", j.dump(2));
    } else {
        fmt::print("{}{}", model_table(cg, ts, materials), memory_table(config, options.ranks));
    }
    return exit_completed;
}

}  // namespace tribosph::app
