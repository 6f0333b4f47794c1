#pragma once

#include <cstddef>
#include <cstdint>

#include "forces/force_laws.hpp"
#include "forces/force_params.hpp"
#include "particles/periodic_box.hpp"

namespace tribosph::forces {

enum class InterfaceRange { pair_h, a_cg };

/// External and interface force constants in SI units, derived once from [drive],
/// [interface] and [load].
struct ForceModel {
    double velocity;  ///< V [m/s], the drive velocity after the start
    /// The start: a slider started at rest (start_velocity 0) with ramp_duration > 0 sees the
    /// drive velocity rise linearly from start_velocity to V over ramp_duration [s]; with
    /// ramp_duration 0 (or a slider started at V) the drive moves at V from t = 0.
    double start_velocity = 0, ramp_duration = 0;
    double K;  ///< [N/m]
    /// 1 along the axes the springs (11) act on (drive.spring_axes), 0 along the others.
    Vec3 spring_axes{1.0, 1.0, 1.0};
    double gamma_dis;  ///< [1/s]
    Vec3 k_interface;  ///< (k_x, k_y, k_z) [N/m]
    InterfaceRange range;
    /// The substrate's a_CG: the period of the corrugation (the equilibrium height is averaged
    /// over one passage of it).
    double a_cg;
    double pair_a_cg;  ///< the range of eq. (12) when range = a_cg: the two bodies' mean a_CG
    double load;       ///< total normal load L [N], acting in −z
    bool load_on_top_layer;
    std::int32_t slider_top_layer = -1;  ///< set by distribute_load
    std::size_t loaded_count = 0;        ///< particles that carry the load (distribute_load)
    particles::PeriodicBox periodic;     ///< set from the geometry: model.periodic_x, _y

    static ForceModel from(const DriveParams& d, const InterfaceParams& i, const LoadParams& l,
                           double a_cg_m, double pair_a_cg_m);

    /// Length of the start (the ramp) [s]: 0 when there is none.
    double start_duration() const { return start_velocity == velocity ? 0.0 : ramp_duration; }

    /// V_d(t): the velocity of the anchors of eq. (11) and the reference V_dis of the slider in
    /// eq. (10) at time t.
    double drive_velocity(double t) const {
        const double ramp = start_duration();
        if (t >= ramp) return velocity;
        return start_velocity + (velocity - start_velocity) * (t / ramp);
    }

    /// D(t) = ∫_0^t V_d: how far the anchors of eq. (11) have moved, x0 + D(t) (V t without a
    /// ramp, to the last bit).
    double drive_travel(double t) const {
        const double ramp = start_duration();
        if (t >= ramp) return 0.5 * (start_velocity + velocity) * ramp + velocity * (t - ramp);
        return start_velocity * t + 0.5 * (velocity - start_velocity) * (t * t / ramp);
    }
};

}  // namespace tribosph::forces
