// The coarse-grained model numbers (SPEC §1 table) and the lattice layout (SPEC §2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "config/config_error.hpp"
#include "model/cg_model.hpp"
#include "model/lattice_builder.hpp"
#include "model/model_params.hpp"
#include "sph/sph_params.hpp"

namespace tribosph::model {
namespace {

/// Whether `text` contains `part` (with the text in the failure message).
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// The default configuration with [model] set to `p`.
config::Config with_model(const ModelParams& p) {
    config::Config c;
    c.model = p;
    return c;
}

CgModel build(long n_l) {
    ModelParams p;
    p.n_l = n_l;
    return build_cg_model(with_model(p));
}

struct TableRow {
    long n_l;
    double a_cg_um;
    double m_cg_kg;
    std::array<long, 3> substrate, slider;
    long n_cg;
    long n_f;
};

// SPEC §1 table; N_f = slider cells x * y.
const TableRow kTable[] = {
    {3000, 0.855, 5.0076e-15, {60, 20, 10}, {20, 20, 10}, 16000, 400},
    {1000, 0.285, 1.8547e-16, {180, 60, 30}, {60, 60, 30}, 432000, 3600},
    {500, 0.1425, 2.3183e-17, {360, 120, 60}, {120, 120, 60}, 3456000, 14400},
};

TEST(CgModel, PaperTable) {
    for (const TableRow& row : kTable) {
        SCOPED_TRACE("N_l = " + std::to_string(row.n_l));
        const CgModel cg = build(row.n_l);
        EXPECT_EQ(cg.substrate.n_l, row.n_l);
        EXPECT_NEAR(cg.a_cg_m, row.a_cg_um * 1e-6, 1e-12 * row.a_cg_um * 1e-6);
        // The table's masses have 5 significant digits.
        EXPECT_NEAR(cg.substrate.m_cg_kg, row.m_cg_kg, 1e-4 * row.m_cg_kg);
        EXPECT_EQ(cg.substrate.cells, row.substrate);
        EXPECT_EQ(cg.slider.cells, row.slider);
        EXPECT_EQ(cg.n_cg, row.n_cg);
        EXPECT_EQ(cg.substrate.count() + cg.slider.count(), row.n_cg);
        EXPECT_EQ(cg.n_f, row.n_f);
        EXPECT_EQ(cg.n_substrate_top, row.substrate[0] * row.substrate[1]);
        // Two fixed substrate layers (the default).
        EXPECT_EQ(cg.n_fixed, 2 * row.substrate[0] * row.substrate[1]);
        EXPECT_NEAR(cg.n_atom, 864e12, 1e-9 * 864e12);
        // N_CG · 2 N_l³ = N_atom
        const double nl3 = std::pow(static_cast<double>(row.n_l), 3);
        EXPECT_NEAR(static_cast<double>(cg.n_cg) * 2.0 * nl3, cg.n_atom, 1e-9 * cg.n_atom);
        EXPECT_NEAR(cg.substrate.a_m, 2.85e-10, 1e-15 * 2.85e-10);
        EXPECT_NEAR(cg.substrate.rho0, 7860.0, 1e-12 * 7860.0);
    }
}

TEST(CgModel, MassFromAtomsAndSmoothingLength) {
    const CgModel cg = build(3000);
    // m = 55.845 g/mol / N_A; M_CG = 2 N_l³ m
    const double m = 55.845e-3 / 6.02214076e23;
    EXPECT_NEAR(cg.substrate.atom_mass_kg, m, 1e-12 * m);
    EXPECT_NEAR(cg.substrate.m_cg_kg, 2.0 * 27e9 * m, 1e-12 * cg.substrate.m_cg_kg);
    // h0 = η (M_CG/ρ0)^{1/3} = 1.2 · (5.00757e-15 / 7860)^{1/3} = 1.2 · 0.86049 µm
    EXPECT_NEAR(cg.substrate.h0_m, 1.2 * std::cbrt(cg.substrate.m_cg_kg / 7860.0),
                1e-12 * cg.substrate.h0_m);
    EXPECT_NEAR(cg.substrate.h0_m, 1.03259e-6, 1e-4 * 1.03259e-6);
    // The sc density 2m/a_BCC³ = 8.012 g/cm³ is NOT the default ρ0 (SPEC §1 note).
    EXPECT_NEAR(2.0 * m / std::pow(2.85e-10, 3), 8012.0, 1.0);
}

TEST(CgModel, NL2000IsValid) {
    // 30000 bcc cells along the slider z: N_l = 2000 divides every dimension.
    const CgModel cg = build(2000);
    EXPECT_EQ(cg.slider.cells, (std::array<long, 3>{30, 30, 15}));
    EXPECT_EQ(cg.substrate.cells, (std::array<long, 3>{90, 30, 15}));
    EXPECT_EQ(cg.n_cg, 54000);
    EXPECT_EQ(cg.n_f, 900);
    EXPECT_NEAR(cg.a_cg_m, 0.57e-6, 1e-12 * 0.57e-6);
}

TEST(CgModel, NearestValidLevelIsADivisorOfTheCellCounts) {
    // Found by scripts/fuzz-config.sh: n_l = 50077810 once searched level by level for minutes.
    // Valid levels divide gcd(60000, 30000, 180000) = 30000, so the nearest is 30000 itself;
    // 7 lies between 6 and 8 (both valid) and takes the lower.
    for (const auto& [n_l, nearest] : {std::pair{50077810L, "= 30000"}, std::pair{7L, "= 6"}}) {
        ModelParams p;
        p.n_l = n_l;
        const auto error = geometry_error(with_model(p));
        ASSERT_TRUE(error.has_value()) << n_l;
        EXPECT_TRUE(Contains(error->message, std::string("nearest valid n_l ") + nearest))
            << error->message;
    }
}

TEST(CgModel, NL1600IsRejectedWithNearestValid) {
    // a_CG = 0.456 µm: the slider's 17.10 µm is 37.5 cells. Valid N_l divide 30000; the nearest
    // to 1600 is 1500 (next above: 1875).
    try {
        build(1600);
        FAIL() << "N_l = 1600 was accepted";
    } catch (const config::ConfigError& e) {
        const std::string msg = e.what();
        EXPECT_TRUE(Contains(msg, "slider x"));  // the body and the dimension
        EXPECT_TRUE(Contains(msg, "n_l"));
        EXPECT_TRUE(Contains(msg, "1500"));  // the nearest valid N_l
        EXPECT_FALSE(Contains(msg, "1875"));
    }
    ModelParams p;
    p.n_l = 1600;
    EXPECT_TRUE(geometry_error(with_model(p)).has_value());
    EXPECT_FALSE(geometry_error(config::Config{}).has_value());
}

TEST(CgModel, SubstrateDimensionNamed) {
    // Only the substrate's x is off: 51.30 -> 51.50 µm is not a whole number of 0.855 µm cells.
    ModelParams p;
    p.substrate_um = {51.50, 17.10, 8.55};
    try {
        build_cg_model(with_model(p));
        FAIL() << "substrate x = 51.50 um was accepted";
    } catch (const config::ConfigError& e) {
        EXPECT_TRUE(Contains(e.what(), "substrate x"));
    }
}

TEST(CgModel, NeighboursInCutoff) {
    // κ h0 / a_CG = 3 · 1.2 · (M/ρ0)^{1/3} / a_CG = 3.6 · 0.86049/0.855 ≈ 3.623: count the sc
    // lattice points with 0 < |n| < 3.623 by brute force.
    const CgModel cg = build(3000);
    const double reach = 3.0 * cg.substrate.h0_m / cg.a_cg_m;
    long count = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            for (int k = -4; k <= 4; ++k) {
                const double r = std::sqrt(double(i * i + j * j + k * k));
                if (r > 0 && r < reach) ++count;
            }
    EXPECT_GT(count, 100);
    EXPECT_EQ(cg.substrate.neighbours_in_cutoff, count);
}

TEST(Lattice, ReferenceLayoutAndTags) {
    ModelParams p;  // N_l = 3000
    const CgModel cg = build_cg_model(with_model(p));
    particles::ParticleState s;
    particles::ParticleTags t;
    build_lattice(cg, p, LatticePart::whole(cg), s, t);
    const double a = cg.a_cg_m;
    ASSERT_EQ(s.size(), 16000u);
    ASSERT_EQ(t.body.size(), 16000u);

    long n_slider = 0, n_fixed = 0;
    double sub_top_z = -1e300, sub_min_x = 1e300, sub_max_x = -1e300;
    double sl_bot_z = 1e300, sl_min_x = 1e300, sl_max_x = -1e300;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_NEAR(t.mass[i], cg.substrate.m_cg_kg, 1e-12 * cg.substrate.m_cg_kg);
        EXPECT_EQ(t.x0[i], s.x[i]);
        EXPECT_EQ(t.y0[i], s.y[i]);
        EXPECT_EQ(t.z0[i], s.z[i]);
        // y cells shared by both bodies: ((j + ½) a)
        const double jy = s.y[i] / a - 0.5;
        EXPECT_NEAR(jy, std::round(jy), 1e-9);
        if (t.is_slider(i)) {
            ++n_slider;
            EXPECT_FALSE(t.fixed[i]);
            sl_bot_z = std::min(sl_bot_z, s.z[i]);
            sl_min_x = std::min(sl_min_x, s.x[i]);
            sl_max_x = std::max(sl_max_x, s.x[i]);
        } else {
            // substrate at ((i+½)a, (j+½)a, (k+½)a), layer k
            EXPECT_NEAR(s.z[i], (t.layer[i] + 0.5) * a, 1e-9 * a);
            const double ix = s.x[i] / a - 0.5;
            EXPECT_NEAR(ix, std::round(ix), 1e-9);
            sub_top_z = std::max(sub_top_z, s.z[i]);
            sub_min_x = std::min(sub_min_x, s.x[i]);
            sub_max_x = std::max(sub_max_x, s.x[i]);
            if (t.fixed[i]) {
                ++n_fixed;
                EXPECT_LT(t.layer[i], 2);
            } else {
                EXPECT_GE(t.layer[i], 2);
            }
        }
    }
    EXPECT_EQ(n_slider, 4000);
    EXPECT_EQ(n_fixed, 2400);
    EXPECT_EQ(n_fixed, cg.n_fixed);
    // Substrate top layer at (10 − ½) a; slider bottom one a_CG above it.
    EXPECT_NEAR(sub_top_z, 9.5 * a, 1e-9 * a);
    EXPECT_NEAR(sl_bot_z - sub_top_z, a, 1e-9 * a);
    // x: substrate spans 60 cells, slider 20 starting at the substrate's low-x end.
    EXPECT_NEAR(sub_min_x, 0.5 * a, 1e-9 * a);
    EXPECT_NEAR(sub_max_x, 59.5 * a, 1e-9 * a);
    EXPECT_NEAR(sl_min_x, 0.5 * a, 1e-9 * a);
    EXPECT_NEAR(sl_max_x, 19.5 * a, 1e-9 * a);

    // Tags: slider bottom = N_f particles of the lowest slider layer; substrate top likewise.
    ASSERT_EQ(t.slider_bottom.size(), 400u);
    EXPECT_EQ(static_cast<long>(t.slider_bottom.size()), cg.n_f);
    ASSERT_EQ(t.substrate_top.size(), 1200u);
    ASSERT_EQ(t.slider_top.size(), 400u);
    std::set<std::uint32_t> unique(t.slider_bottom.begin(), t.slider_bottom.end());
    EXPECT_EQ(unique.size(), 400u);
    for (std::uint32_t i : t.slider_bottom) {
        EXPECT_TRUE(t.is_slider(i));
        EXPECT_EQ(t.layer[i], 0);
        EXPECT_NEAR(s.z[i], sl_bot_z, 1e-9 * a);
    }
    for (std::uint32_t i : t.substrate_top) {
        EXPECT_FALSE(t.is_slider(i));
        EXPECT_EQ(t.layer[i], 9);
        EXPECT_NEAR(s.z[i], sub_top_z, 1e-9 * a);
        EXPECT_FALSE(t.fixed[i]);
    }
    for (std::uint32_t i : t.slider_top) {
        EXPECT_TRUE(t.is_slider(i));
        EXPECT_EQ(t.layer[i], 9);
        EXPECT_NEAR(s.z[i], sl_bot_z + 9.0 * a, 1e-9 * a);
    }
    // Bottom and top particles sit exactly a_CG apart vertically above each other at t = 0.
    std::size_t above = 0;
    for (std::uint32_t i : t.slider_bottom)
        for (std::uint32_t j : t.substrate_top)
            if (std::abs(s.x[i] - s.x[j]) < 1e-9 * a && std::abs(s.y[i] - s.y[j]) < 1e-9 * a) {
                ++above;
                EXPECT_NEAR(s.z[i] - s.z[j], a, 1e-9 * a);
            }
    EXPECT_EQ(above, 400u);
}

TEST(Lattice, OffsetAndFixedLayers) {
    ModelParams p;
    p.slider_x_offset_um = 1.71;  // two cells
    p.fixed_substrate_layers = 3;
    const CgModel cg = build_cg_model(with_model(p));
    particles::ParticleState s;
    particles::ParticleTags t;
    build_lattice(cg, p, LatticePart::whole(cg), s, t);
    const double a = cg.a_cg_m;
    double sl_min_x = 1e300;
    long n_fixed = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (t.is_slider(i)) sl_min_x = std::min(sl_min_x, s.x[i]);
        n_fixed += t.fixed[i];
    }
    EXPECT_NEAR(sl_min_x, 1.71e-6 + 0.5 * a, 1e-9 * a);
    EXPECT_EQ(n_fixed, 3 * 1200);
    EXPECT_EQ(cg.n_fixed, 3 * 1200);
}

}  // namespace
}  // namespace tribosph::model
