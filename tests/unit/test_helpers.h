// Small helpers shared by the unit tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace mrc::test {

inline std::string sharedData(const std::string& relative) { return std::string(MRC_SHARED_DATA_DIR) + "/" + relative; }

// Skips the current test with a clear message when ../shared/data is absent.
#define MRC_REQUIRE_SHARED_DATA(relative)                                                        \
    do {                                                                                         \
        if (!std::filesystem::exists(::mrc::test::sharedData(relative)))                         \
            GTEST_SKIP() << "shared test data not found: " << ::mrc::test::sharedData(relative); \
    } while (0)

// A fresh folder for one test's files.
inline std::string tempDir(const std::string& name) {
    const auto path = std::filesystem::path(MRC_TEST_TMP_DIR) / name;
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    return path.string();
}

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// R with the ordinal package, for the tests that compare our statistics with R's.
inline bool haveROrdinal() { return std::system("Rscript -e 'suppressMessages(library(ordinal))' > /dev/null 2>&1") == 0; }
#define MRC_REQUIRE_R_ORDINAL()                                                                                   \
    do {                                                                                                           \
        if (!::mrc::test::haveROrdinal())                                                                          \
            GTEST_SKIP() << "Rscript with the ordinal package not found (r-base-core and r-cran-ordinal are in "   \
                            "tools/debian-packages.txt)";                                                          \
    } while (0)

// Runs `script` with Rscript in `dir` (as fit.R; errors in fit.err) and returns what it printed;
// a failed run is a test failure naming fit.err.
inline std::string runRscript(const std::string& dir, const std::string& script) {
    writeText(dir + "/fit.R", script);
    const std::string command = "Rscript " + dir + "/fit.R > " + dir + "/fit.txt 2> " + dir + "/fit.err";
    EXPECT_EQ(std::system(command.c_str()), 0) << "Rscript failed: see " << dir << "/fit.err";
    std::ifstream in(dir + "/fit.txt");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace mrc::test
