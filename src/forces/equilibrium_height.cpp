#include "forces/equilibrium_height.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "config/config_error.hpp"
#include "forces/external_forces.hpp"

namespace tribosph::forces {
namespace {

constexpr int kPhases = 64;  ///< x-shifts over one a_CG for Balance::sliding
constexpr int kBisections = 200;

/// Separation (slider lowest layer − substrate highest layer) at t = 0.
struct Pair {
    double dx, dy, dz;
};

/// The pairs that come within `range` for some x-shift in [0, a_CG) and some lift.
std::vector<Pair> candidate_pairs(const ForceModel& m, const particles::ParticleState& s,
                                  const particles::ParticleTags& tags,
                                  const particles::ParticleState& t,
                                  const particles::ParticleTags& t_tags, double range) {
    std::vector<Pair> pairs;
    for (const std::uint32_t i : tags.slider_bottom)
        for (const std::uint32_t j : t_tags.substrate_top) {
            const double dx = m.periodic.dx(s.x[i] - t.x[j]), dy = m.periodic.dy(s.y[i] - t.y[j]);
            if (std::abs(dy) < range && dx > -range - m.a_cg && dx < range)
                pairs.push_back({dx, dy, s.z[i] - t.z[j]});
        }
    return pairs;
}

}  // namespace

double equilibrium_lift(const ForceModel& m, const particles::ParticleState& s,
                        const particles::ParticleTags& tags, const particles::ParticleState& t,
                        const particles::ParticleTags& t_tags, double range, Balance balance,
                        const parallel::Communicator& comm) {
    const std::vector<Pair> pairs = candidate_pairs(m, s, tags, t, t_tags, range);
    std::uint64_t slider = 0;
    for (std::size_t i = 0; i < s.size(); ++i) slider += tags.is_slider(i) && !tags.fixed[i];
    const double stiffness =
        static_cast<double>(comm.sum(slider)) * m.K * m.spring_axes[2];  // springs (11) in z
    const double load = load_per_particle(m) * static_cast<double>(m.loaded_count);
    const int phases = balance == Balance::sliding ? kPhases : 1;

    // Σ_ij F_int^z − N K δ − L at lift δ; decreasing in δ.
    auto net = [&](double lift) {
        double f = 0;
        for (int k = 0; k < phases; ++k) {
            const double shift = m.a_cg * k / phases;
            for (const Pair& p : pairs)
                f += interface_spring_force(m.k_interface, range, p.dx + shift, p.dy,
                                            p.dz + lift)[2];
        }
        return comm.sum(f) / phases - stiffness * lift - load;
    };
    double gap = std::numeric_limits<double>::infinity();
    for (const Pair& p : pairs) gap = std::min(gap, p.dz);
    gap = comm.min(gap);
    if (!std::isfinite(gap)) gap = m.a_cg;
    // Pressed down by up to half the gap first; a load that needs more (a rough face whose few
    // highest particles carry it) by up to 0.9 of it, short of the nearest pair's crossing.
    double lo = -0.5 * gap, hi = range + (stiffness > 0 ? std::abs(load) / stiffness : 0.0);
    if (!(net(lo) > 0)) lo = -0.9 * gap;
    if (!(net(lo) > 0 && net(hi) < 0))
        throw config::ConfigError(fmt::format(
            "drive.slider_start_height = \"equilibrium\": no height of the slider balances the "
            "interface springs, its springs (drive.K_N_m = {:.6g}) and the load ({:.6g} uN)",
            m.K, m.load * 1e6));
    for (int n = 0; n < kBisections && hi - lo > 1e-15 * gap; ++n) {
        const double mid = 0.5 * (lo + hi);
        (net(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace tribosph::forces
