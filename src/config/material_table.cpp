#include "config/material_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "config/config_error.hpp"
#include "config/toml_node_text.hpp"

namespace tribosph::config {

model::Material material_from_table(const toml::table& table, const std::string& name) {
    const auto fail = [&](const toml::node& at, const std::string& what) {
        throw ConfigError(fmt::format("{}: {} = {}: {}", where(at), name, show(at), what));
    };
    for (const auto& [key, node] : table)
        if (std::find(std::begin(model::kMaterialKeys), std::end(model::kMaterialKeys),
                      key.str()) == std::end(model::kMaterialKeys))
            fail(node, fmt::format("unknown key '{}'; a material has the keys lattice, "
                                   "a_angstrom, atomic_mass_g_mol, density_g_cm3, "
                                   "shear_modulus_GPa, bulk_modulus_GPa",
                                   key.str()));
    const auto required = [&](const char* key) -> const toml::node& {
        const toml::node* node = table.get(key);
        if (!node) fail(table, fmt::format("the key '{}' is missing", key));
        return *node;
    };
    model::Material m;
    const toml::node& lattice = required("lattice");
    const std::string kind = lattice.value<std::string>().value_or("");
    if (kind == "sc")
        m.lattice = model::CubicLattice::sc;
    else if (kind == "bcc")
        m.lattice = model::CubicLattice::bcc;
    else if (kind == "fcc")
        m.lattice = model::CubicLattice::fcc;
    else
        fail(lattice,
             "lattice must be one of \"sc\", \"bcc\", \"fcc\" (the CG method needs a "
             "cubic lattice)");
    const auto positive = [&](const char* key, double& value) {
        const toml::node& node = required(key);
        if (!node.is_number()) fail(node, fmt::format("{} must be a number > 0", key));
        value = number_value(node);
        if (!(std::isfinite(value) && value > 0))
            fail(node, fmt::format("{} = {} must be a number > 0", key, value));
    };
    positive("a_angstrom", m.a_angstrom);
    positive("atomic_mass_g_mol", m.atomic_mass_g_mol);
    positive("density_g_cm3", m.density_g_cm3);
    positive("shear_modulus_GPa", m.shear_modulus_GPa);
    positive("bulk_modulus_GPa", m.bulk_modulus_GPa);
    return m;
}

}  // namespace tribosph::config
