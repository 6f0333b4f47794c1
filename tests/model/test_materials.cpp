// The material library (configs/materials.toml) and the CG of any cubic lattice per body (issue
// 35): every metal's handbook density agrees with its lattice's n m / a³; sc, bcc and fcc give
// M_CG = n N_l³ m and the lattice density exactly; a body of its own level; a turned lattice
// keeps its spacing and density; the [material] section's body is the paper's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "model/cg_model.hpp"
#include "model/turned_lattice.hpp"

namespace tribosph::model {
namespace {

constexpr double kAvogadro = 6.02214076e23;
constexpr double kPi = 3.14159265358979323846;

TEST(MaterialLibrary, HoldsTheNineMetalsWithDensitiesTheirLatticesGive) {
    std::set<std::string> names;
    for (const auto& [name, m] : material_library()) {
        names.insert(name);
        const double n = atoms_per_cell(m.lattice), mass = m.atomic_mass_g_mol / kAvogadro;
        const double lattice_density = n * mass / std::pow(m.a_angstrom * 1e-8, 3);  // g/cm³
        EXPECT_NEAR(lattice_density / m.density_g_cm3, 1.0, 0.01) << name;
        EXPECT_GT(m.bulk_modulus_GPa, m.shear_modulus_GPa) << name;  // metals: ν > 1/8
    }
    EXPECT_EQ(names, (std::set<std::string>{"Fe", "W", "Mo", "Cr", "Cu", "Al", "Ni", "Ag", "Au"}));
    for (const char* bcc : {"Fe", "W", "Mo", "Cr"})
        EXPECT_EQ(find_material(bcc)->lattice, CubicLattice::bcc) << bcc;
    for (const char* fcc : {"Cu", "Al", "Ni", "Ag", "Au"})
        EXPECT_EQ(find_material(fcc)->lattice, CubicLattice::fcc) << fcc;
    EXPECT_FALSE(find_material("Zn").has_value());
    EXPECT_EQ(material_names(), "Ag, Al, Au, Cr, Cu, Fe, Mo, Ni, W");
}

/// Both bodies made of `m` at level n_l, 6 × 4 × 3 and 3 × 2 × 2 CG cells.
config::Config made_of(const Material& m, long n_l) {
    config::Config c;
    c.slider.material = c.substrate.material = {"", m};
    c.model.n_l = n_l;
    const double a_um = static_cast<double>(n_l) * m.a_angstrom * 1e-4;
    c.model.substrate_um = {6 * a_um, 4 * a_um, 3 * a_um};
    c.model.slider_um = {3 * a_um, 2 * a_um, 2 * a_um};
    return c;
}

TEST(CgOfCubicLattices, MassSpacingCountAndDensityAreExact) {
    for (const CubicLattice lattice : {CubicLattice::sc, CubicLattice::bcc, CubicLattice::fcc}) {
        SCOPED_TRACE(lattice_name(lattice));
        const Material m{lattice, 3.5, 50.0, 8.0, 40.0, 120.0};
        const CgModel cg = build_cg_model(made_of(m, 1200));
        const double n = atoms_per_cell(lattice), mass = 50.0e-3 / kAvogadro, a = 3.5e-10;
        EXPECT_EQ(n, lattice == CubicLattice::sc ? 1 : lattice == CubicLattice::bcc ? 2 : 4);
        for (const BodyModel* b : {&cg.substrate, &cg.slider}) {
            EXPECT_NEAR(b->m_cg_kg, n * 1200.0 * 1200.0 * 1200.0 * mass, 1e-15 * b->m_cg_kg);
            EXPECT_NEAR(b->a_cg_m, 1200 * a, 1e-15 * b->a_cg_m);
            // The CG lattice holds the metal's density: M_CG / a_CG³ = n m / a³.
            EXPECT_NEAR(b->m_cg_kg / std::pow(b->a_cg_m, 3), n * mass / (a * a * a),
                        1e-12 * n * mass / (a * a * a));
            EXPECT_DOUBLE_EQ(b->rho0, 8000.0);
        }
        EXPECT_EQ(cg.substrate.count(), 72);
        EXPECT_EQ(cg.slider.count(), 12);
        EXPECT_EQ(cg.n_cg, 84);
        EXPECT_EQ(cg.n_f, 6);
        // N_atom = n N_l³ per particle.
        EXPECT_NEAR(cg.n_atom, 84 * n * 1200.0 * 1200.0 * 1200.0, 1e-12 * cg.n_atom);
    }
}

TEST(CgOfCubicLattices, EachBodyItsOwnMaterialAndLevel) {
    // A Cu slider at N_l = 2400 on an Fe substrate at 3000: the slider's a_CG 0.8676 µm against
    // the substrate's 0.85995 µm, each body's own M_CG, ρ0 and h0; the track's a_CG the
    // substrate's.
    config::Config c;
    c.slider.material.name = "Cu";
    c.slider.n_l = 2400;
    c.substrate.material.name = "Fe";
    c.model.slider_um = {17.35152, 17.35152, 8.67576};
    c.model.substrate_um = {51.597, 17.199, 8.5995};
    const CgModel cg = build_cg_model(c);
    EXPECT_EQ(cg.slider.n_l, 2400);
    EXPECT_EQ(cg.substrate.n_l, 3000);
    EXPECT_NEAR(cg.slider.a_cg_m, 2400 * 3.6149e-10, 1e-15);
    EXPECT_NEAR(cg.substrate.a_cg_m, 3000 * 2.8665e-10, 1e-15);
    EXPECT_NEAR(cg.slider.m_cg_kg, 4 * std::pow(2400.0, 3) * 63.546e-3 / kAvogadro, 1e-27);
    EXPECT_NEAR(cg.substrate.m_cg_kg, 2 * std::pow(3000.0, 3) * 55.845e-3 / kAvogadro, 1e-27);
    EXPECT_EQ(cg.slider.material.lattice, CubicLattice::fcc);
    EXPECT_DOUBLE_EQ(cg.slider.rho0, 8960.0);
    EXPECT_DOUBLE_EQ(cg.substrate.rho0, 7874.0);
    EXPECT_EQ(cg.slider.cells, (std::array<long, 3>{20, 20, 10}));
    EXPECT_EQ(cg.substrate.cells, (std::array<long, 3>{60, 20, 10}));
    EXPECT_DOUBLE_EQ(cg.a_cg_m, cg.substrate.a_cg_m);
    EXPECT_DOUBLE_EQ(cg.h0_max_m, std::max(cg.slider.h0_m, cg.substrate.h0_m));
    EXPECT_FALSE(cg.slider.material_section);
}

TEST(CgOfCubicLattices, TheMaterialSectionIsThePapersIron) {
    // No [slider]/[substrate] material: both bodies are the [material] section's bcc Fe, with
    // sph.bulk_modulus_GPa as K (the paper's presets: today's numbers).
    const CgModel cg = build_cg_model(config::Config{});
    for (const BodyModel* b : {&cg.substrate, &cg.slider}) {
        EXPECT_TRUE(b->material_section);
        EXPECT_EQ(b->material, (Material{CubicLattice::bcc, 2.85, 55.845, 7.86, 52.5, 170.0}));
        EXPECT_DOUBLE_EQ(b->rho0, 7860.0);
    }
}

/// The smallest distance between two points of the layer.
double nearest_distance(const BodyColumns& l) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < l.size(); ++p)
        for (std::size_t q = p + 1; q < l.size(); ++q)
            best = std::min(best, std::hypot(l.x[p] - l.x[q], l.y[p] - l.y[q]));
    return best;
}

TEST(TurnedLattice, KeepsItsSpacingAndDensity) {
    // A 20 × 20 block of a = 1: at any angle the kept points are a lattice of spacing a (nearest
    // neighbours 1 apart) with one point per a² inside the block: the count is the area 400
    // within the points the boundary cuts, of order its perimeter, and inside an interior disc of
    // radius 7 it is the disc's lattice count π 49 ± its circumference.
    for (const double deg : {0.0, 1.0, 7.5, 20.0, 30.0, 45.0, 63.0}) {
        SCOPED_TRACE(deg);
        const BodyColumns layer = turned_layer(1.0, 20, 20, deg * kPi / 180.0);
        EXPECT_NEAR(nearest_distance(layer), 1.0, 1e-12);
        EXPECT_NEAR(static_cast<double>(layer.size()), 400.0, 20.0);
        long in_disc = 0;
        for (std::size_t p = 0; p < layer.size(); ++p) {
            EXPECT_GE(layer.x[p], 0.0);
            EXPECT_LT(layer.x[p], 20.0);
            EXPECT_GE(layer.y[p], 0.0);
            EXPECT_LT(layer.y[p], 20.0);
            in_disc += std::hypot(layer.x[p] - 10.0, layer.y[p] - 10.0) < 7.0;
        }
        EXPECT_NEAR(static_cast<double>(in_disc), kPi * 49.0, 2.0 * kPi * 7.0);
    }
    // Angle 0 gives the block's own cell centres; 90 degrees the same set.
    const BodyColumns straight = turned_layer(1.0, 20, 20, 0.0);
    ASSERT_EQ(straight.size(), 400u);
    for (std::size_t p = 0; p < straight.size(); ++p) {
        EXPECT_DOUBLE_EQ(straight.x[p], static_cast<double>(straight.i[p]) + 0.5);
        EXPECT_DOUBLE_EQ(straight.y[p], static_cast<double>(straight.j[p]) + 0.5);
    }
    EXPECT_EQ(turned_layer(1.0, 20, 20, kPi / 2).size(), 400u);
}

TEST(TurnedLattice, ABodyTurnedKeepsWholeLayersOfTheSamePoints) {
    config::Config c;
    c.slider.lattice_angle_deg = 20.0;
    const CgModel cg = build_cg_model(c);
    ASSERT_TRUE(cg.slider.columns.has_value());
    EXPECT_EQ(cg.n_f, static_cast<long>(cg.slider.columns->size()));
    EXPECT_EQ(cg.slider.count(), cg.n_f * 10);
    EXPECT_NEAR(cg.slider.angle_rad, 20.0 * kPi / 180.0, 1e-15);
    EXPECT_FALSE(cg.substrate.columns.has_value());
}

}  // namespace
}  // namespace tribosph::model
