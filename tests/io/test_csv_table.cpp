#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "io/csv_table.hpp"

namespace tribosph::io {
namespace {

/// Writes `text` to a fresh file in the test temporary directory and returns its path.
std::filesystem::path write_file(const std::string& name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

/// The message of the std::runtime_error that read_csv_table(path) throws ("" if none).
std::string error_of(const std::filesystem::path& path) {
    try {
        read_csv_table(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(CsvTable, ReadsHeaderCommentsAndColumns) {
    const auto path = write_file("series.csv",
                                 "# tribosph time series\n"
                                 "step,time_s,sliding_m,F_fri_N\n"
                                 "0,0,0,1.5e-7\n"
                                 "\n"
                                 "  # a comment in the middle\n"
                                 "1, 2.85e-10 ,2.85e-8,-3\r\n"
                                 "2,5.7e-10,5.7e-8,nan\n");
    const CsvTable t = read_csv_table(path);
    ASSERT_EQ(t.names.size(), 4u);
    EXPECT_EQ(t.names[1], "time_s");
    EXPECT_EQ(t.source, path);
    ASSERT_EQ(t.column("step").size(), 3u);
    EXPECT_DOUBLE_EQ(t.column("time_s")[1], 2.85e-10);
    EXPECT_DOUBLE_EQ(t.column("F_fri_N")[0], 1.5e-7);
    EXPECT_DOUBLE_EQ(t.column("F_fri_N")[1], -3.0);
    EXPECT_TRUE(std::isnan(t.column("F_fri_N")[2]));
    EXPECT_TRUE(t.has("sliding_m"));
    EXPECT_FALSE(t.has("CoF"));
}

TEST(CsvTable, HeaderOnlyGivesEmptyColumns) {
    const CsvTable t = read_csv_table(write_file("empty.csv", "a,b\n"));
    ASSERT_EQ(t.columns.size(), 2u);
    EXPECT_TRUE(t.column("b").empty());
}

TEST(CsvTable, MissingColumnNamesFileAndColumn) {
    const auto path = write_file("few.csv", "a,b\n1,2\n");
    const CsvTable t = read_csv_table(path);
    try {
        t.column("CoF");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_NE(what.find("CoF"), std::string::npos) << what;
    }
}

TEST(CsvTable, MalformedLinesNameFileAndLine) {
    const auto wrong_width = write_file("width.csv", "# c\na,b\n1,2\n3\n");
    EXPECT_NE(error_of(wrong_width).find(wrong_width.string() + ":4:"), std::string::npos)
        << error_of(wrong_width);

    const auto not_number = write_file("word.csv", "a,b\n1,2\n3,x4\n");
    EXPECT_NE(error_of(not_number).find(not_number.string() + ":3:"), std::string::npos);
    EXPECT_NE(error_of(not_number).find("'x4'"), std::string::npos);

    EXPECT_NE(error_of(write_file("trail.csv", "a,b\n1,2,\n")).find(":2:"), std::string::npos);
    EXPECT_NE(error_of(write_file("junk.csv", "a\n1.5abc\n")).find(":2:"), std::string::npos);
    EXPECT_NE(error_of(write_file("blank.csv", "a\n\n,\n")).find(":3:"), std::string::npos);
}

TEST(CsvTable, BadHeaderOrFileIsAnError) {
    EXPECT_NE(error_of(write_file("dup.csv", "a,b,a\n1,2,3\n")).find("twice"), std::string::npos);
    EXPECT_NE(error_of(write_file("hole.csv", "a,,c\n")).find(":1:"), std::string::npos);
    EXPECT_NE(error_of(write_file("nohead.csv", "# only a comment\n\n")).find("no header"),
              std::string::npos);
    const std::filesystem::path missing =
        std::filesystem::path(::testing::TempDir()) / "does_not_exist.csv";
    EXPECT_NE(error_of(missing).find(missing.string()), std::string::npos);
}

TEST(CsvTable, SignsAndExponentsParse) {
    const CsvTable t = read_csv_table(write_file("signs.csv", "x\n+1.25\n-2E3\n1e-300\ninf\n"));
    const auto& x = t.column("x");
    ASSERT_EQ(x.size(), 4u);
    EXPECT_DOUBLE_EQ(x[0], 1.25);
    EXPECT_DOUBLE_EQ(x[1], -2000.0);
    EXPECT_DOUBLE_EQ(x[2], 1e-300);
    EXPECT_TRUE(std::isinf(x[3]));
    EXPECT_FALSE(error_of(write_file("plusminus.csv", "x\n+-1\n")).empty());
}

}  // namespace
}  // namespace tribosph::io
