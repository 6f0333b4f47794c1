#include "model/turned_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace tribosph::model {

BodyColumns turned_layer(double a, long nx, long ny, double angle) {
    const double lx = static_cast<double>(nx) * a, ly = static_cast<double>(ny) * a;
    const double cx = 0.5 * lx, cy = 0.5 * ly, c = std::cos(angle), s = std::sin(angle);
    // The unturned points that can land in the block lie within its half-diagonal of C.
    const double reach = 0.5 * std::hypot(lx, ly) + a;
    const long i_lo = static_cast<long>(std::floor((cx - reach) / a)),
               i_hi = static_cast<long>(std::ceil((cx + reach) / a));
    const long j_lo = static_cast<long>(std::floor((cy - reach) / a)),
               j_hi = static_cast<long>(std::ceil((cy + reach) / a));
    BodyColumns layer;
    long i_min = i_hi, j_min = j_hi;
    for (long j = j_lo; j <= j_hi; ++j)
        for (long i = i_lo; i <= i_hi; ++i) {
            const double px = (static_cast<double>(i) + 0.5) * a - cx,
                         py = (static_cast<double>(j) + 0.5) * a - cy;
            const double x = cx + c * px - s * py, y = cy + s * px + c * py;
            if (!(x >= 0.0 && x < lx && y >= 0.0 && y < ly)) continue;
            layer.x.push_back(x), layer.y.push_back(y);
            layer.i.push_back(i), layer.j.push_back(j);
            i_min = std::min(i_min, i), j_min = std::min(j_min, j);
        }
    for (auto& i : layer.i) i -= i_min;
    for (auto& j : layer.j) j -= j_min;
    return layer;
}

}  // namespace tribosph::model
