// An output place that cannot be written (docs/checkpoints.md: What survives a failure) is bad
// input: exit status 2 naming the path and the reason, before anything is created — a file in the
// way of
// --out, a parent that is not a directory, a directory this user may not write into (for run
// --out, run --restart and sweep --out). (A file system mounted read-only is the same check,
// access(2) answering EROFS; it needs root to set up and is checked by hand, see
// docs/checkpoints.md.)
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

TEST(OutputPlace, AFileInTheWayIsBadInput) {
    TempDir tmp;
    const fs::path file = tmp.work / "file";
    write_text(file, "not a directory\n");
    Result r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(file), tmp.io, "a");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "error: --out " + file.string() +
                                    ": exists and is not a "
                                    "directory\n"));
    const fs::path below = file / "runs" / "one";
    r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(below), tmp.io, "b");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(
        r.err, "error: --out " + below.string() + ": " + file.string() + ": not a directory\n"));
    EXPECT_EQ(listing(tmp.work), std::set<std::string>{"file"});
}

TEST(OutputPlace, ADirectoryThatMayNotBeWrittenIsBadInput) {
    TempDir tmp;
    const fs::path run = tmp.work / "run", locked = tmp.work / "locked";
    ASSERT_EQ(run_tribosph("run " + quote(kReference16k) + " --out " + quote(run) +
                               " --quiet --set run.steps=2",
                           tmp.io, "first")
                  .status,
              0);
    fs::create_directories(locked);
    // Read and enter, no write: for root too when the runs below drop to user nobody.
    ASSERT_EQ(::chmod(locked.c_str(), 0555), 0);
    ASSERT_EQ(::chmod(run.c_str(), 0555), 0);
    const std::string as_user = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 "
                                                   "--clear-groups"
                                                 : "";
    const auto before = contents(run);

    Result r = run_tribosph("run " + quote(kReference16k) + " --out " + quote(locked / "new"),
                            tmp.io, "out", as_user);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "error: --out " + (locked / "new").string() + ": " +
                                    locked.string() + ": cannot write there: Permission denied\n"));
    r = run_tribosph("run --restart " + quote(run) + " --set run.steps=4", tmp.io, "restart",
                     as_user);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(
        r.err, "error: --restart " + run.string() + ": cannot write there: Permission denied\n"));
    const fs::path sweep = tmp.work / "sweep.toml";
    write_text(sweep, "base = " + quote(kReference16k) + "\n[[case]]\n");  // a literal string
    r = run_tribosph("sweep " + quote(sweep) + " --out " + quote(locked / "sweep"), tmp.io, "sweep",
                     as_user);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(Contains(r.err, "error: --out " + (locked / "sweep").string() + ": " +
                                    locked.string() + ": cannot write there: Permission denied\n"));

    EXPECT_TRUE(fs::is_empty(locked));
    EXPECT_EQ(contents(run), before);
    ::chmod(locked.c_str(), 0755);
    ::chmod(run.c_str(), 0755);
}

}  // namespace
}  // namespace tribosph::e2e
