#include "integrate/simulation_checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "integrate/simulation.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::integrate {

SimulationCheckpoint SimulationCheckpoint::capture(const Simulation& sim) {
    SimulationCheckpoint c;
    c.steps_done = sim.steps_done_;
    c.dt = sim.dt_;
    c.state = sim.state_;
    c.rates = sim.rates_;
    c.contacts = sim.contacts_;
    c.list_x = sim.list_origin_.x;
    c.list_y = sim.list_origin_.y;
    c.list_z = sim.list_origin_.z;
    c.list_kappa_h_max = sim.list_origin_.kappa_h_max;
    c.neighbour_builds = sim.neighbour_rebuilds();
    return c;
}

void SimulationCheckpoint::restore(Simulation& sim) const {
    const std::size_t n = sim.state_.size();
    if (state.size() != n || rates.ax.size() != n || list_x.size() != n)
        throw std::invalid_argument(
            fmt::format("the checkpoint holds {} particles, the model has {}", state.size(), n));
    if (dt != sim.dt_)
        throw std::invalid_argument(fmt::format(
            "the checkpoint's time step is {:.17g} s, the configuration gives {:.17g} s", dt,
            sim.dt_));
    sim.state_ = state;
    sim.last_good_ = state;
    sim.rates_ = rates;
    sim.steps_done_ = steps_done;
    sim.contacts_ = contacts;

    particles::ParticleState at_build;  // VerletList::build reads the positions only
    at_build.x = list_x;
    at_build.y = list_y;
    at_build.z = list_z;
    sim.list_.build(at_build, sim.tags_, list_kappa_h_max, sim.skin_, sim.sph_.cross_body,
                    sim.sph_.periodic);
    sim.list_origin_ = {list_x, list_y, list_z, list_kappa_h_max};
    sim.builds_restored_ = neighbour_builds;
    sim.builds_at_restore_ = sim.list_.builds();

    // Not needed by the next step (it recomputes them first), but courant() reads them.
    sph::update_derived_fields(sim.sph_, sim.state_, sim.tags_, sim.derived_);
}

void SimulationCheckpoint::rewind_to_last_good(Simulation& sim) {
    sim.state_ = sim.last_good_;
    sim.steps_done_ -= 1;
    sph::update_derived_fields(sim.sph_, sim.state_, sim.tags_, sim.derived_);
    const auto& h = sim.derived_.h;
    const double kappa_h_max = sim.sph_.kappa * *std::max_element(h.begin(), h.end());
    sim.list_.build(sim.state_, sim.tags_, kappa_h_max, sim.skin_, sim.sph_.cross_body,
                    sim.sph_.periodic);
    sim.list_origin_ = {sim.state_.x, sim.state_.y, sim.state_.z, kappa_h_max};
    sim.evaluate_rates();
}

}  // namespace tribosph::integrate
