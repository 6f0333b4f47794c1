#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "particles/field_allocator.hpp"

namespace tribosph::particles {

/// Which solid a particle belongs to (SPEC §2: SPH sums stay within one body).
enum class Body : std::uint8_t { substrate = 0, slider = 1 };

/// The evolved fields, stored per field (structure of arrays). These are what the neighbour
/// loops read and what a halo exchange or checkpoint must carry. Owner: integrate::Simulation.
struct ParticleState {
    Field x, y, z;        ///< position [m]
    Field vx, vy, vz;     ///< velocity [m/s]
    Field rho;            ///< density [kg/m³], eq. (1)
    Field u;              ///< specific internal energy [J/kg], eq. (3)
    Field sxx, syy, szz;  ///< deviatoric stress S [Pa], eq. (7), symmetric
    Field sxy, sxz, syz;  ///< and traceless
    double time = 0;      ///< simulated time [s]

    std::size_t size() const { return x.size(); }
    void resize(std::size_t n);
};

/// Per-particle bookkeeping set by the model builder; it does not change during a run, except
/// which rank holds a particle (gid, owned: set by parallel::Decomposition).
struct ParticleTags {
    std::vector<std::uint32_t> gid;   ///< global id: the particle's index in the whole model
    std::vector<std::uint8_t> owned;  ///< 1: this rank integrates it; 0: a ghost (a copy)
    Field mass;                       ///< [kg]
    Field x0, y0, z0;                 ///< initial position = spring anchor of eq. (11) at t = 0
    std::vector<Body> body;
    std::vector<std::int32_t> layer;  ///< lattice layer index k within its body
    std::vector<std::uint8_t> fixed;  ///< 1: position and velocity held (substrate bottom)
    /// 1: on its body's surface toward the other body, with no particle of its own body on that
    /// side (the lowest of its column in the slider, the highest in the substrate): where the
    /// interface springs (12) act. For flat blocks the slider's lowest and the substrate's
    /// highest layer.
    std::vector<std::uint8_t> surface;
    // Indices of the owned particles of three layers (model::list_layers):
    std::vector<std::uint32_t> slider_bottom;  ///< the slider's surface particles (N_f)
    std::vector<std::uint32_t> substrate_top;  ///< the substrate's surface particles
    std::vector<std::uint32_t> slider_top;     ///< the slider's highest layer

    bool is_slider(std::size_t i) const { return body[i] == Body::slider; }
    /// One rank holds the whole model: gid = index, every particle owned.
    void own_all();
};

/// Quantities derived from the state at each rate evaluation (never integrated).
struct DerivedFields {
    Field h;    ///< smoothing length η (m/ρ)^{1/3}
    Field p;    ///< pressure (EOS)
    Field c;    ///< sound speed (EOS)
    Field vol;  ///< particle volume m/ρ (eqs. 8–9)
    /// σ/ρ² = (−p δ + S)/ρ², the per-particle factor of eqs. (2)–(3)
    Field txx, tyy, tzz, txy, txz, tyz;
    /// The stress part of a^{n+1} (eq. 2 without Π; accelerations pass): the per-particle
    /// completion of the next step's start bracket (Rates::du_start) once a^{n+1} is known
    Field ax_stress, ay_stress, az_stress;
    /// The artificial viscosity's part of a^{n+1} (eq. 2 with 5; accelerations pass): its heat
    /// is booked in the pass with v^{n+1/2}, and completed once a^{n+1} is known to the heat
    /// with v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}, the velocity its force acts with in the
    /// half-kicks on either side of t^{n+1}
    Field ax_visc, ay_visc, az_visc;

    void resize(std::size_t n);
};

/// Time derivatives of the evolved fields and the per-particle external forces.
struct Rates {
    Field drho, du;
    Field du_visc;     ///< artificial-viscosity part of du (energy budget)
    Field ax, ay, az;  ///< total acceleration (SPH + external / m)
    Field dsxx, dsyy, dszz, dsxy, dsxz, dsyz;
    Field fx_int, fy_int, fz_int;  ///< interface force of eq. (12) per particle
    /// The first half of the staggered scheme's energy bracket (eq. 3) of the next step: Σ_j m_j
    /// of σ/ρ² with the kernel gradient of the step's start times v_ij^{n+1/2} (formed in the
    /// accelerations pass of the step before, or in the state pass of a run's first step; the
    /// accelerations pass adds it to du). Carried from step to step: checkpointed.
    Field du_start;

    void resize(std::size_t n);
};

}  // namespace tribosph::particles
