// What the memory pre-flight reads of the system (app/memory_available.cpp): /proc/meminfo,
// cgroup memory files (v2 "max", v1's "no limit"), and the limit that binds.
#include <gtest/gtest.h>

#include <cmath>

#include "app/memory_available.hpp"

namespace tribosph::app {
namespace {

TEST(MemoryAvailable, ReadsMemAvailableOfMeminfo) {
    const char* meminfo =
        "MemTotal:       24570740 kB\nMemFree:        21020164 kB\n"
        "MemAvailable:   22138624 kB\nBuffers:           45244 kB\n";
    ASSERT_TRUE(meminfo_available(meminfo));
    EXPECT_DOUBLE_EQ(*meminfo_available(meminfo), 22138624.0 * 1024);
    EXPECT_FALSE(meminfo_available("MemTotal: 1 kB\n"));
}

TEST(MemoryAvailable, ReadsCgroupLimits) {
    EXPECT_DOUBLE_EQ(*cgroup_bytes("8589934592\n"), 8589934592.0);
    EXPECT_FALSE(cgroup_bytes("max\n"));                  // v2: no limit
    EXPECT_FALSE(cgroup_bytes("9223372036854771712\n"));  // v1: no limit
    EXPECT_FALSE(cgroup_bytes(""));
}

TEST(MemoryAvailable, NamesTheLimitAndSharesTheMachine) {
    const MemoryAvailable one = memory_available(1), two = memory_available(2);
    EXPECT_FALSE(one.limit.empty());
    EXPECT_GT(one.bytes, 0.0);
    if (std::isfinite(one.bytes) && one.limit.find("MemAvailable") != std::string::npos) {
        EXPECT_NE(two.limit.find("shared by the 2 ranks"), std::string::npos) << two.limit;
        EXPECT_LT(two.bytes, 0.75 * one.bytes);  // about half (MemAvailable moves a little)
    }
}

}  // namespace
}  // namespace tribosph::app
