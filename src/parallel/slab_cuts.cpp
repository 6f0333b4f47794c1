#include "parallel/slab_cuts.hpp"

#include <algorithm>
#include <limits>

namespace tribosph::parallel {

SlabCuts SlabCuts::balanced(const std::vector<double>& x, const std::vector<particles::Body>& body,
                            int ranks) {
    SlabCuts s;
    for (int b = 0; b < 2; ++b) {
        std::vector<double> xs;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (static_cast<int>(body[i]) == b) xs.push_back(x[i]);
        if (xs.empty()) continue;
        double mean = 0;
        for (const double v : xs) mean += v;
        mean /= static_cast<double>(xs.size());
        std::sort(xs.begin(), xs.end());
        for (int r = 1; r < ranks; ++r) {
            // Halfway between the plane holding the r-th quantile and the plane below it.
            const std::size_t q = xs.size() * static_cast<std::size_t>(r) / ranks;
            const double at = xs[std::min(q, xs.size() - 1)];
            const auto below = std::lower_bound(xs.begin(), xs.end(), at);
            // More ranks than planes: this rank gets none of the body.
            const double cut = below == xs.begin() ? -std::numeric_limits<double>::infinity()
                                                   : 0.5 * (at + below[-1]);
            s.cuts_[static_cast<std::size_t>(b)].push_back(cut - mean);
        }
        auto& c = s.cuts_[static_cast<std::size_t>(b)];
        std::sort(c.begin(), c.end());
    }
    return s;
}

int SlabCuts::owner(particles::Body body, double x_rel) const {
    const auto& c = cuts_[static_cast<std::size_t>(body)];
    return static_cast<int>(std::upper_bound(c.begin(), c.end(), x_rel) - c.begin());
}

}  // namespace tribosph::parallel
