// Small helpers shared by the unit tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

}  // namespace mrc::test
