#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/energy_ledger.hpp"
#include "integrate/simulation_checkpoint.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::io {

/// The contents of DIR/checkpoint.h5: all a run needs to continue exactly (docs/checkpoints.md
/// and restart).
struct Checkpoint {
    std::string config_toml;  ///< the effective configuration (config::to_toml)
    integrate::SimulationCheckpoint simulation;
    particles::ParticleTags tags;  ///< mass, x0, y0, z0, body, layer, fixed (stored to
                                   ///< check the model; the index lists are not)
    analysis::EnergyLedger::Saved ledger;
    std::size_t n_particles = 0;  ///< of the model, as read (the arrays may hold some rows only)
    /// io::source_commit() of the binary that wrote it ("unknown" from one that did not say)
    std::string tribosph_commit;
};

/// What write_checkpoint reads: the simulation's parts by reference (the ledger's few numbers by
/// value), so that each rank writes straight from its own arrays: those of its particles (owned
/// and ghosts, sorted by global id), of which it writes the owned ones (`tags.gid`,
/// `tags.owned`).
struct CheckpointView {
    const std::string& config_toml;
    integrate::SimulationCheckpointView simulation;
    const particles::ParticleTags& tags;
    analysis::EnergyLedger::Saved ledger;
};

/// Writes `checkpoint` to `file` whole or not at all (FILE.tmp, synced, then renamed over
/// `file`), every rank of `comm` its owned particles' rows (collective; one file through MPI-IO
/// on several ranks), with a checksum of every dataset and attribute that does not depend on
/// the rank count, stored as the root attribute `checksum`: a 64-bit FNV-1a hash of the
/// attributes' names and values and of each dataset's name and RowChecksum, in the file's order.
/// Throws io::OutputError (on every rank) if it cannot be written.
///
/// Layout (format version 4): root attributes `format` ("tribosph checkpoint"),
/// `format_version`, `config_toml`, `n_particles`, `step`, `dt_s`, `time_s`, `contacts`,
/// `neighbour_builds`, `list_kappa_h_max_m`; groups `state` (x y z vx vy vz rho u sxx syy szz sxy
/// sxz syz), `rates` (drho du du_visc ax ay az dsxx dsyy dszz dsxy dsxz dsyz fx_int fy_int
/// fz_int), `tags` (mass x0 y0 z0 body layer fixed), `neighbors` (x_build y_build z_build), each
/// a dataset of n_particles values in SI units by global id, and `ledger` (attributes: the works
/// and the previous observation's fields, the energy guard's scale_max_J, reference_residual_J and
/// has_reference).
void write_checkpoint(const std::filesystem::path& file, const CheckpointView& checkpoint,
                      const parallel::Communicator& comm = parallel::Communicator::serial());

/// Reads and verifies a checkpoint, every row. Throws io::InputError (exit status 2) naming the
/// file if it is missing, unreadable, not a tribosph checkpoint, of another format version,
/// inconsistent, or damaged (checksum mismatch).
Checkpoint read_checkpoint(const std::filesystem::path& file);

/// Verifies a checkpoint's checksum, streaming every dataset `chunk_rows` values at a time (it
/// never holds more than a chunk of the model). Throws io::InputError as read_checkpoint does.
void verify_checkpoint(const std::filesystem::path& file,
                       std::size_t chunk_rows = std::size_t{1} << 20);

/// Reads the rows `rows` (global ids, ascending) of every per-particle dataset and all the other
/// fields of a checkpoint, without verifying it (one rank of a restart verifies the file for
/// all): `simulation` and `tags` then hold those rows, in that order, and only those are read
/// from the file (an HDF5 point selection); no rows gives the scalars alone. Throws
/// io::InputError as read_checkpoint does, but for the checksum.
Checkpoint read_checkpoint_rows(const std::filesystem::path& file,
                                const std::vector<std::uint32_t>& rows);

}  // namespace tribosph::io
