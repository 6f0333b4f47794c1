#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/memory_check.hpp"
#include "app/model_report.hpp"
#include "config/config_loader.hpp"
#include "sph/sph_model.hpp"

namespace tribosph::app {

int model_command(const ModelOptions& options) {
    const auto config = config::load_config(options.config, options.overrides);
    const auto cg = model::build_cg_model(config);
    const auto ts = integrate::choose_time_step(config, cg);
    const auto sph = sph::SphModel::from(config, cg);  // (checks that run.precision can hold it)
    const std::string precision = sph.mixed_precision ? "mixed" : "double";
    const std::array<std::string, 2> materials = {model::material_label(config.substrate),
                                                  model::material_label(config.slider)};
    if (options.json) {
        auto j = model_json(cg, ts, materials);
        j.update(memory_json(config, options.ranks));
        j["precision"] = precision;
        fmt::print("{}\n", j.dump(2));
    } else {
        fmt::print("{}precision              {} (run.precision: the SPH pair passes)\n{}",
                   model_table(cg, ts, materials), precision, memory_table(config, options.ranks));
    }
    return exit_completed;
}

}  // namespace tribosph::app
