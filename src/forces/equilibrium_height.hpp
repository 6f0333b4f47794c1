#pragma once

#include "forces/force_model.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {

/// How the slider's height is balanced by equilibrium_lift(): at its initial place, or averaged
/// over one a_CG of sliding.
enum class Balance { at_rest, sliding };

/// The rigid z-shift δ of the slider, its anchors of eq. (11) left where they are, at which the
/// z-forces on it balance:
///   Σ_ij F_int,ij^z(δ) − N_slider K δ − L = 0,
/// the interface springs (12) between its lowest layer and the substrate's highest layer (range
/// `range`: h_ij = h0 at the initial density, or a_CG), its springs (11) and the load. With
/// Balance::sliding the interface force is averaged over x-shifts of the slider spread evenly
/// over one a_CG (what a slider at V meets on average); with Balance::at_rest it is taken at the
/// initial place. The slider is treated as rigid: its elastic compression under these forces
/// (the interface pushes its lowest layer, springs and load act on all of it) is of order 1e-3
/// of the interface overlap or less in the 16k model up to k_x = 2000 K. Collective: each rank
/// passes its own particles at t = 0 (`slider`, `slider_tags`: the slider's lowest layer and its
/// free particles are taken from them) and the substrate's highest-layer particles those can
/// meet (`substrate`, `substrate_tags`, built for the purpose; substrate_top is used); the sums
/// go over the ranks. Found by bisection; throws config::ConfigError when nothing balances (no
/// spring holds the slider and the load does not press it down).
double equilibrium_lift(const ForceModel& model, const particles::ParticleState& slider,
                        const particles::ParticleTags& slider_tags,
                        const particles::ParticleState& substrate,
                        const particles::ParticleTags& substrate_tags, double range,
                        Balance balance,
                        const parallel::Communicator& comm = parallel::Communicator::serial());

}  // namespace tribosph::forces
