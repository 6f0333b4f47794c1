#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "integrate/time_step.hpp"
#include "model/cg_model.hpp"

namespace tribosph::app {

/// The CG model's numbers, each body's (`materials`: what each is made of, model::material_label,
/// substrate first) and the chosen time step as JSON (`tribosph model --json`).
nlohmann::json model_json(const model::CgModel& cg, const integrate::TimeStep& ts,
                          const std::array<std::string, 2>& materials);
/// The same as a human-readable table, a column per body.
std::string model_table(const model::CgModel& cg, const integrate::TimeStep& ts,
                        const std::array<std::string, 2>& materials);

}  // namespace tribosph::app
