#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tribosph::io {

/// One per-particle array of a snapshot file: its dataset name (unit in the name), the number
/// of components (1: scalar, 3: vector, dataset n × 3) and whether it holds integers (int32)
/// rather than doubles. Shared by the HDF5 writer and the XDMF description.
struct SnapshotField {
    const char* name;
    std::size_t components;
    bool integer;
};

/// The dataset of the particle positions [m], n × 3 (the XDMF geometry): in the box [0, L) along
/// a periodic axis (model.periodic_x, _y), as they are elsewhere.
inline constexpr const char* kSnapshotPositions = "position_m";

/// On a periodic box only: the image counts (int32, n × 3: periods along x, y, z between the
/// position in the box and the unwrapped one) and the unwrapped (continuous) positions [m], the
/// geometry of the XDMF file's second collection, "particles_unwrapped".
inline constexpr const char* kSnapshotImages = "image_count";
inline constexpr const char* kSnapshotUnwrapped = "unwrapped_position_m";

/// The attribute arrays of a snapshot, in file order: velocity, body (0 substrate, 1 slider),
/// material (the index of the particle's material: 0 the substrate's, 1 the slider's, which the
/// root attributes material_0 and material_1 describe), lattice layer, fixed flag, density,
/// pressure (EOS of the stored ρ, u), specific internal energy, the deviatoric stress S (eq. 7),
/// its von Mises equivalent sqrt(3/2 S:S), the interface force of eq. (12) on each particle and its
/// contact flag (1: at least one interface spring, a non-zero interface force: the contact
/// patches).
inline constexpr SnapshotField kSnapshotFields[] = {
    {"velocity_m_s", 3, false}, {"body", 1, true},
    {"material", 1, true},      {"layer", 1, true},
    {"fixed", 1, true},         {"density_kg_m3", 1, false},
    {"pressure_Pa", 1, false},  {"internal_energy_J_kg", 1, false},
    {"S_xx_Pa", 1, false},      {"S_yy_Pa", 1, false},
    {"S_zz_Pa", 1, false},      {"S_xy_Pa", 1, false},
    {"S_xz_Pa", 1, false},      {"S_yz_Pa", 1, false},
    {"von_mises_Pa", 1, false}, {"interface_force_N", 3, false},
    {"contact", 1, true},
};

/// One snapshot of a series: its step, simulated time, particle count, file name (relative
/// to the snapshots directory) and whether it holds the periodic box's image counts and
/// unwrapped positions.
struct SnapshotEntry {
    long step = 0;
    double time_s = 0;
    std::size_t n_particles = 0;
    std::string file;
    bool periodic = false;
};

/// The XDMF (version 2) text of a snapshot series: a temporal collection "particles" of uniform
/// grids, one per entry, each a Polyvertex topology over the positions with every kSnapshotFields
/// array as a node attribute, referencing the HDF5 datasets as FILE:/DATASET; when the entries
/// are periodic, a second collection "particles_unwrapped" of the same attributes over the
/// unwrapped positions, and the image counts as an attribute of both.
std::string xdmf_series(const std::vector<SnapshotEntry>& entries);

}  // namespace tribosph::io
