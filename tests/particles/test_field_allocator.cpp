#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "particles/field_allocator.hpp"
#include "particles/particle_fields.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::particles {
namespace {

std::uintptr_t address(const Field& f) {
    return reinterpret_cast<std::uintptr_t>(f.data());
}

TEST(FieldAllocator, EveryArrayStartsOnACacheLine) {
    for (const std::size_t n : {1u, 7u, 8u, 1000u, 432000u}) {
        const Field f(n, 1.0);
        EXPECT_EQ(address(f) % 64, 0u) << n << " values";
    }
}

// The pair loop reads one cluster's 8 values of up to 20 fields at the same index: the arrays
// must not all begin at one offset within a page, or those lines share one cache set.
TEST(FieldAllocator, TheFieldsOfOneStructBeginAtDifferentPageOffsets) {
    DerivedFields d;
    d.resize(432000);
    ParticleState s;
    s.resize(432000);
    std::set<std::uintptr_t> offsets;
    std::size_t fields = 0;
    const auto add = [&](const Field& f) { offsets.insert(address(f) % 4096), ++fields; };
    for_each_field(d, add);
    for_each_field(s, add);
    EXPECT_EQ(fields, 30u);
    EXPECT_EQ(offsets.size(), fields);
}

TEST(FieldAllocator, ArraysGrowCopyAndSwapLikeAnyVector) {
    Field a(5, 2.0);
    for (int k = 0; k < 5000; ++k) a.push_back(k);  // reallocates many times
    Field b = a;
    EXPECT_EQ(b, a);
    EXPECT_EQ(address(b) % 64, 0u);
    Field c(3, 0.0);
    c.swap(b);
    EXPECT_EQ(c.size(), 5005u);
    EXPECT_EQ(c[5004], 4999.0);
    EXPECT_EQ(b.size(), 3u);
    b.clear(), b.shrink_to_fit();
    EXPECT_TRUE(b.empty());
}

}  // namespace
}  // namespace tribosph::particles
