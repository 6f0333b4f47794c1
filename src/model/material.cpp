#include "model/material.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <string_view>

#include "config/config_error.hpp"
#include "config/material_table.hpp"

namespace tribosph::model {

/// configs/materials.toml as compiled in (cmake/materials_data.cpp.in).
extern const char* const kMaterialsToml;

int atoms_per_cell(CubicLattice lattice) {
    switch (lattice) {
        case CubicLattice::sc:
            return 1;
        case CubicLattice::fcc:
            return 4;
        default:
            return 2;
    }
}

const char* lattice_name(CubicLattice lattice) {
    switch (lattice) {
        case CubicLattice::sc:
            return "sc";
        case CubicLattice::fcc:
            return "fcc";
        default:
            return "bcc";
    }
}

const std::vector<std::pair<std::string, Material>>& material_library() {
    static const std::vector<std::pair<std::string, Material>> library = [] {
        std::vector<std::pair<std::string, Material>> metals;
        const toml::table root = toml::parse(std::string_view(kMaterialsToml),
                                             std::string_view("configs/materials.toml"));
        for (const auto& [name, node] : root) {
            const toml::table* table = node.as_table();
            if (!table)
                throw config::ConfigError(
                    fmt::format("configs/materials.toml: '{}' is not a table", name.str()));
            metals.emplace_back(std::string(name.str()),
                                config::material_from_table(
                                    *table, fmt::format("materials.toml [{}]", name.str())));
        }
        return metals;
    }();
    return library;
}

std::optional<Material> find_material(const std::string& name) {
    for (const auto& [key, material] : material_library())
        if (key == name) return material;
    return std::nullopt;
}

std::string material_names() {
    std::string names;
    for (const auto& [key, material] : material_library())
        names += (names.empty() ? "" : ", ") + key;
    return names;
}

std::string material_toml(const Material& m) {
    return fmt::format(
        "{{ lattice = \"{}\", a_angstrom = {}, atomic_mass_g_mol = {}, density_g_cm3 = {}, "
        "shear_modulus_GPa = {}, bulk_modulus_GPa = {} }}",
        lattice_name(m.lattice), m.a_angstrom, m.atomic_mass_g_mol, m.density_g_cm3,
        m.shear_modulus_GPa, m.bulk_modulus_GPa);
}

}  // namespace tribosph::model
