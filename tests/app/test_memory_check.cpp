// The memory pre-flight of `tribosph run` (docs/mpi.md: Memory): a model that does not fit is
// refused with exit status 2 before anything is allocated or created, saying what it needs, what
// may be used and how many ranks of this size fit; run.skip_memory_check lets it start (and fail as
// it will); `tribosph model` prints the estimate, per rank with --ranks.
#include <gtest/gtest.h>

#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // it reserves terabytes of address space: no RLIMIT_AS
#else
constexpr bool kAddressSanitizer = false;
#endif

TEST(MemoryCheck, RefusesAModelThatDoesNotFitBeforeAllocating) {
    TempDir tmp;
    const fs::path dir = tmp.work / "huge";
    // N_l = 100: 432 million particles, some 300 GiB.
    const Result r = run_tribosph(
        "run " + quote(kReference16k) + " --out " + quote(dir) + " --set model.n_l=100", tmp.io);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err,
                         "error: run: not enough memory: the model (432000000 particles) "
                         "needs about "));
    EXPECT_TRUE(Contains(r.err, "GiB per rank, but this process may use "));
    EXPECT_TRUE(Contains(r.err, "0 ranks of this size would fit here"));
    EXPECT_TRUE(Contains(r.err, "run.skip_memory_check = true"));
    EXPECT_FALSE(fs::exists(dir));
}

TEST(MemoryCheck, NamesAnAddressSpaceLimitAndCanBeSkipped) {
    if (kAddressSanitizer) GTEST_SKIP() << "AddressSanitizer cannot run under RLIMIT_AS";
    TempDir tmp;
    const std::string run = "run " + quote(kReference16k) + " --out " + quote(tmp.work / "run");
    // N_l = 600: 2 million particles, about 1.6 GiB; 1 GB of address space (on 2 ranks each
    // would need a little more than the 920 MiB it has).
    Result r =
        run_tribosph(run + " --set model.n_l=600", tmp.io, "checked", "prlimit --as=1000000000");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "(RLIMIT_AS (ulimit -v) of 0.931 GiB, less the "));
    EXPECT_TRUE(Contains(r.err,
                         "; 0 ranks of this size would fit here, and on 3 ranks, each "
                         "with "));
    // N_l = 200 (54 million particles) in 150 MB: skipped, the check lets the run start
    // building the model, which fails to allocate at once (a plain error, exit status 1).
    const std::string huge = run + " --set model.n_l=200 --quiet";
    r = run_tribosph(huge, tmp.io, "refused", "prlimit --as=150000000");
    EXPECT_EQ(r.status, 2) << r.err;
    r = run_tribosph(huge + " --set run.skip_memory_check=true", tmp.io, "skipped",
                     "prlimit --as=150000000");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(Contains(r.err, "error: std::bad_alloc"));
    EXPECT_FALSE(fs::exists(tmp.work / "run"));
}

TEST(MemoryCheck, ModelPrintsTheEstimatePerRank) {
    TempDir tmp;
    Result r = run_tribosph("model " + quote(kReference16k), tmp.io, "one");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(Contains(r.out,
                         "memory per rank        32.3 MiB (1 rank, 16000 particles on the "
                         "largest)\nmemory available       "));
    r = run_tribosph("model " + quote(kReference16k) + " --ranks 3 --json", tmp.io, "three");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "\"particles_per_rank\": 7800"));  // test_memory_estimate
    EXPECT_TRUE(Contains(r.out, "\"ranks\": 3"));
    EXPECT_TRUE(Contains(r.out, "\"memory_available_limit\": "));
    EXPECT_EQ(run_tribosph("model " + quote(kReference16k) + " --ranks 0", tmp.io, "zero").status,
              2);
}

}  // namespace
}  // namespace tribosph::e2e
