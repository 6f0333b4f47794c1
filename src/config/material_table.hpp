#pragma once

// A material table (configs/materials.toml, or a body's own `material = { ... }`) read into a
// model::Material, every key checked.

#include <toml++/toml.h>

#include <string>

#include "model/material.hpp"

namespace tribosph::config {

/// The six keys of model::kMaterialKeys from `table`, each required, none other allowed; the
/// lattice one of "sc", "bcc", "fcc" (cubic lattices only), the numbers finite and > 0. Throws
/// ConfigError naming the file and line, `name` (e.g. "slider.material" or "materials.toml [Cu]"),
/// the key, the value and what is allowed.
model::Material material_from_table(const toml::table& table, const std::string& name);

}  // namespace tribosph::config
