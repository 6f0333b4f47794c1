#include "integrate/simulation_checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "integrate/simulation.hpp"
#include "particles/particle_fields.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::integrate {

SimulationCheckpointView SimulationCheckpoint::view_in_place(const Simulation& sim) {
    const auto& o = sim.list_origin_;
    return {sim.steps_done_,
            sim.dt_,
            sim.state_,
            sim.rates_,
            sim.contacts_,
            o.x,
            o.y,
            o.z,
            o.kappa_h_max,
            sim.neighbour_rebuilds(),
            sim.start_bracket_known_};
}

void SimulationCheckpoint::restore(Simulation& sim) const {
    const auto owned = static_cast<std::size_t>(
        std::count(sim.tags_.owned.begin(), sim.tags_.owned.end(), std::uint8_t{1}));
    if (state.size() != owned || rates.ax.size() != owned || list_x.size() != owned)
        throw std::invalid_argument(fmt::format(
            "the checkpoint holds {} particles' rows, this rank owns {}", state.size(), owned));
    if (dt != sim.dt_)
        throw std::invalid_argument(fmt::format(
            "the checkpoint's time step is {:.17g} s, the configuration gives {:.17g} s", dt,
            sim.dt_));
    // The rows are those of this rank's owned particles (as built, in global-id order): they
    // take them, then the decomposition moves each particle to its owner at the last list build
    // (the positions there decide it) and fetches the ghosts.
    auto particles = sim.local_particles();
    sim.decomposition_.drop_ghosts(particles);
    parallel::FieldSet from, to;
    particles::for_each_field(state, [&](const auto& v) { from.add_read_only(v); });
    particles::for_each_field(rates, [&](const auto& v) { from.add_read_only(v); });
    from.add_read_only(list_x), from.add_read_only(list_y), from.add_read_only(list_z);
    particles::for_each_field(sim.state_, [&](auto& v) { to.add(v); });
    particles::for_each_field(sim.rates_, [&](auto& v) { to.add(v); });
    to.add(sim.list_origin_.x), to.add(sim.list_origin_.y), to.add(sim.list_origin_.z);
    for (std::size_t i = 0; i < owned; ++i) to.assign(i, from, i);
    sim.state_.time = state.time;
    sim.last_good_ = sim.state_;
    sim.list_origin_.kappa_h_max = list_kappa_h_max;
    sim.steps_done_ = steps_done;
    sim.contacts_ = contacts;
    sim.start_bracket_known_ = start_bracket_known;
    sim.decomposition_.redistribute(particles, list_kappa_h_max + sim.skin_);
    sim.adopt_local_particles();

    particles::ParticleState at_build;  // VerletList::build reads the positions only
    at_build.x.assign(sim.list_origin_.x.begin(), sim.list_origin_.x.end());
    at_build.y.assign(sim.list_origin_.y.begin(), sim.list_origin_.y.end());
    at_build.z.assign(sim.list_origin_.z.begin(), sim.list_origin_.z.end());
    sim.list_.build(at_build, sim.tags_, list_kappa_h_max, sim.skin_, sim.sph_.cross_body,
                    sim.sph_.periodic);
    sim.builds_restored_ = neighbour_builds;
    sim.builds_at_restore_ = sim.list_.builds();

    // Not needed by the next step (it recomputes them first), but courant() reads them.
    sph::update_derived_fields(sim.sph_, sim.state_, sim.tags_, sim.derived_);
}

void SimulationCheckpoint::rewind_to_last_good(Simulation& sim) {
    sim.state_ = sim.last_good_;
    sim.steps_done_ -= 1;
    sim.start_bracket_known_ = false;  // the failed step replaced it with its own next one
    // The failed step may have built the list from non-finite positions: rebuild it here.
    sim.evaluate_rates(true);
}

}  // namespace tribosph::integrate
