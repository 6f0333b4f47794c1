#pragma once

// For the lane-by-lane functions of src/sph (T = double or Lanes): the Lanes form must give, in
// every lane, what the scalar form gives for that lane's argument.

#include <gtest/gtest.h>

#include <cstddef>

#include "sph/lanes.hpp"

namespace tribosph::sph::test {

/// f(Lanes) against f(double) lane by lane, over `blocks` × 8 arguments x_of(0), x_of(1), ….
template <class F, class X>
void expect_lanes_give_the_scalar_result(F f, X x_of, std::size_t blocks) {
    for (std::size_t block = 0; block < blocks; ++block) {
        Lanes x;
        for (std::size_t l = 0; l < lane_count; ++l) x[l] = x_of(block * lane_count + l);
        const Lanes r = f(x);
        for (std::size_t l = 0; l < lane_count; ++l)
            ASSERT_EQ(r[l], f(static_cast<double>(x[l]))) << "x = " << x[l];
    }
}

}  // namespace tribosph::sph::test
