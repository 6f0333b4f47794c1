#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "integrate/time_step.hpp"
#include "model/cg_model.hpp"

namespace tribosph::app {

/// The CG model's numbers and the chosen time step as JSON (`tribosph model --json`).
nlohmann::json model_json(const model::CgModel& cg, const integrate::TimeStep& ts);
/// The same as a human-readable table.
std::string model_table(const model::CgModel& cg, const integrate::TimeStep& ts);

}  // namespace tribosph::app
