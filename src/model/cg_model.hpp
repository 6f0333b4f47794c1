#pragma once

#include <array>
#include <optional>
#include <string>

#include "model/model_params.hpp"
#include "sph/sph_params.hpp"

namespace tribosph::model {

/// Lattice counts of one body in CG cells along x, y, z.
struct BodyLattice {
    std::array<long, 3> cells{};
    long count() const { return cells[0] * cells[1] * cells[2]; }
};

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

/// The numbers of the two-step coarse-graining bcc -> sc -> CG (SPEC §1; paper, "The CG model").
struct CgModel {
    long n_l = 0;
    double a_bcc_m = 0;       ///< bcc (and first sc) lattice constant
    double atom_mass_kg = 0;  ///< m
    double n_atom = 0;        ///< atoms in slider + substrate, 2 per bcc cell
    double m_cg_kg = 0;       ///< M_CG = 2 N_l³ m
    double a_cg_m = 0;        ///< a_CG = N_l a_BCC
    BodyLattice slider, substrate;
    long n_cg = 0;  ///< N_CG = N_atom / (2 N_l³)
    long n_f = 0;   ///< particles of the slider's lowest layer
    long n_substrate_top = 0;
    long n_fixed = 0;
    double rho0 = 0;                ///< initial density [kg/m³]
    double h0_m = 0;                ///< initial smoothing length η (M_CG/ρ0)^{1/3}
    long neighbours_in_cutoff = 0;  ///< lattice neighbours of an interior particle within κ h0
    TrackLayout layout = TrackLayout::finite;
};

/// Builds the CG numbers; throws config::ConfigError when a body dimension is not a whole
/// number of CG cells (naming the body, the dimension and the nearest valid N_l).
CgModel build_cg_model(const MaterialParams& material, const ModelParams& model,
                       const sph::SphParams& sph);

/// Why a geometry does not fit: the configuration key at fault and the explanation.
struct GeometryError {
    std::string key;
    std::string message;
};

/// Nullopt if every body dimension is a whole number of bcc cells and of CG cells at model.n_l.
std::optional<GeometryError> geometry_error(const MaterialParams& material,
                                            const ModelParams& model);

}  // namespace tribosph::model
