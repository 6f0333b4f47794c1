#pragma once

#include <cstddef>
#include <cstdint>

#include "forces/force_laws.hpp"
#include "forces/force_params.hpp"
#include "particles/periodic_y.hpp"

namespace tribosph::forces {

enum class InterfaceRange { pair_h, a_cg };

/// External and interface force constants in SI units, derived once from [drive],
/// [interface] and [load].
struct ForceModel {
    double velocity;   ///< V [m/s]
    double K;          ///< [N/m]
    double gamma_dis;  ///< [1/s]
    Vec3 k_interface;  ///< (k_x, k_y, k_z) [N/m]
    InterfaceRange range;
    double a_cg;  ///< used when range = a_cg
    double load;  ///< total normal load L [N], acting in −z
    bool load_on_top_layer;
    std::int32_t slider_top_layer = -1;  ///< set by distribute_load
    std::size_t loaded_count = 0;        ///< particles that carry the load (distribute_load)
    particles::PeriodicY periodic;       ///< set from the geometry when model.periodic_y

    static ForceModel from(const DriveParams& d, const InterfaceParams& i, const LoadParams& l,
                           double a_cg_m);
};

}  // namespace tribosph::forces
