#pragma once

// The cubic metals a body can be made of (configs/materials.toml, docs/materials.md): the
// paper's two-step coarse-graining bcc -> sc -> sc(N_l) holds for any cubic lattice, with n atoms
// per cubic cell (sc 1, bcc 2, fcc 4) and M_CG = n N_l³ m.

#include <optional>
#include <string>
#include <vector>

namespace tribosph::model {

enum class CubicLattice { sc, bcc, fcc };

/// Atoms per cubic cell: 1 (sc), 2 (bcc), 4 (fcc).
int atoms_per_cell(CubicLattice lattice);
/// "sc", "bcc", "fcc".
const char* lattice_name(CubicLattice lattice);

/// One cubic metal: its lattice, lattice constant, atomic mass, density (ρ0 of the SPH) and
/// isotropic moduli (μ of eq. (7), K of the linear equation of state).
struct Material {
    CubicLattice lattice = CubicLattice::bcc;
    double a_angstrom = 0;
    double atomic_mass_g_mol = 0;
    double density_g_cm3 = 0;
    double shear_modulus_GPa = 0;
    double bulk_modulus_GPa = 0;

    bool operator==(const Material&) const = default;
};

/// What a body is made of (slider.material, substrate.material): the [material] section (the
/// paper's bcc Fe; `name` empty, no `own`), a metal of the library by name, or the user's own
/// material given as a table of the same keys (`own`).
struct MaterialChoice {
    std::string name;
    std::optional<Material> own;

    bool uses_material_section() const { return name.empty() && !own; }
    bool operator==(const MaterialChoice&) const = default;
};

/// The metals of configs/materials.toml (compiled into the binary), in name order.
const std::vector<std::pair<std::string, Material>>& material_library();

/// The library's metal `name`, or nullopt.
std::optional<Material> find_material(const std::string& name);

/// The library's names, comma-separated, for messages ("Fe, W, Mo, ...").
std::string material_names();

/// The keys of a material table, in the order the file and the writer use.
inline constexpr const char* kMaterialKeys[] = {"lattice",           "a_angstrom",
                                                "atomic_mass_g_mol", "density_g_cm3",
                                                "shear_modulus_GPa", "bulk_modulus_GPa"};

/// A material as an inline TOML table, every key (values exact: shortest round-trip form).
std::string material_toml(const Material& m);

}  // namespace tribosph::model
