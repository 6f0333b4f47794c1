#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "model/material.hpp"
#include "model/relief.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::model {

/// How the bodies meet along x, the sliding direction (model.periodic_x and the x lengths).
enum class TrackLayout {
    finite,          ///< the paper's layout: the slider stops where the substrate ends
    finite_slider,   ///< a ring track of length L_x with a shorter slider: two edges, no end
    periodic_slider  ///< a ring track with a slider as long as it: an infinite interface
};

/// The layout's name in outputs ("finite", "periodic_track_finite_slider",
/// "periodic_track_periodic_slider") and its description for `tribosph model`.
const char* layout_name(TrackLayout layout);
const char* layout_description(TrackLayout layout);

/// The columns of a carved body (turned, slider.lattice_angle_deg ≠ 0, or shaped, its `shape`
/// not flat): each column's centre (x, y) from the block's low corner, its lattice indices (i,
/// j) counted from the smallest kept ones, and the layers [k_lo, k_hi) its relief keeps. A turned
/// body's columns are its CG lattice turned about z through the block's centre, those whose cell
/// centre lies inside the block (model::turned_layer); an unturned one's, the block's cells.
struct BodyColumns {
    std::vector<double> x, y;
    std::vector<long> i, j;
    std::vector<std::int32_t> k_lo, k_hi;
    std::size_t size() const { return x.size(); }
    long particles() const {
        long n = 0;
        for (std::size_t c = 0; c < size(); ++c) n += k_hi[c] - k_lo[c];
        return n;
    }
};

/// One body's coarse-grained lattice (SPEC §1; paper, "The CG model"): the metal's cubic cell of
/// n atoms → sc → sc(N_l), a CG particle of M_CG = n N_l³ m on a simple-cubic lattice of
/// a_CG = N_l a, whatever the metal's own lattice.
struct BodyModel {
    Material material;
    bool material_section = true;  ///< made of the [material] section (the paper's bcc Fe)
    long n_l = 0;
    double a_m = 0;           ///< the metal's cubic lattice constant a
    double atom_mass_kg = 0;  ///< m
    double m_cg_kg = 0;       ///< M_CG = n N_l³ m
    double a_cg_m = 0;        ///< a_CG = N_l a
    double rho0 = 0;          ///< ρ0: the material's density [kg/m³]
    double h0_m = 0;          ///< initial smoothing length η (M_CG/ρ0)^{1/3}
    /// The body's block in whole a_CG along x, y, z (a turned body: the block it is carved to).
    std::array<long, 3> cells{};
    double angle_rad = 0;                ///< the lattice's turn about z (the slider; 0: none)
    Relief relief;                       ///< its face toward the other body (flat: the block's)
    std::optional<BodyColumns> columns;  ///< set when turned or shaped
    long neighbours_in_cutoff = 0;       ///< lattice neighbours of an interior particle in κ h0

    /// Columns (particles of its surface toward the other body), and particles of the body.
    long layer_count() const {
        return columns ? static_cast<long>(columns->size()) : cells[0] * cells[1];
    }
    long count() const { return columns ? columns->particles() : layer_count() * cells[2]; }
};

/// The CG model of both bodies (SPEC §1–2).
struct CgModel {
    BodyModel substrate, slider;
    double n_atom = 0;  ///< atoms in slider + substrate (n per cubic cell)
    /// The substrate's a_CG: the period of the corrugation the slider crosses, the unit of the
    /// sliding distance in the analysis (one a_CG of window start, periods, energy per a_CG).
    double a_cg_m = 0;
    /// The larger of the bodies' h0: the unit of the Verlet skin and of the neighbour radius.
    double h0_max_m = 0;
    long n_cg = 0;  ///< particles of both bodies
    long n_f = 0;   ///< particles of the slider's lowest layer
    long n_substrate_top = 0;
    long n_fixed = 0;
    TrackLayout layout = TrackLayout::finite;

    const BodyModel& body(particles::Body b) const {
        return b == particles::Body::slider ? slider : substrate;
    }
};

/// What a body is made of, resolved: the [material] section's iron (with sph.bulk_modulus_GPa as
/// its K), a metal of the library, or the body's own table.
Material body_material(const config::Config& config, const BodyParams& body);

/// What a body is made of, in words: "[material]" (the section: the paper's iron), the
/// library's name, or "own" (a table of its own).
std::string material_label(const BodyParams& body);

/// Builds the CG numbers of both bodies from [material], [model], [slider], [substrate] and
/// [sph]; throws config::ConfigError when a geometry does not fit (see geometry_error).
CgModel build_cg_model(const config::Config& config);

/// Why a geometry does not fit: the configuration key at fault and the explanation.
struct GeometryError {
    std::string key;
    std::string message;
};

/// Nullopt if every body dimension is a whole number of its metal's cubic cells and of its CG
/// cells at its level, the periodic boundaries fit the bodies, and a turned slider keeps whole
/// layers; else the key at fault (model.n_l, slider.n_l, model.slider_um, ...) and why, naming
/// the body and the dimension and, for a level, the nearest valid one.
std::optional<GeometryError> geometry_error(const config::Config& config);

}  // namespace tribosph::model
