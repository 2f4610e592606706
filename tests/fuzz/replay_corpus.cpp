// Replays a fuzz corpus (seeds and every crasher found so far) through the targets without
// libFuzzer, so `ctest` checks on every build that no input known to have crashed crashes again.
//   mrc_fuzz_replay TARGET PATH...   (files, or folders of files)
#include "fuzz_targets.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s TARGET PATH...\n", argv[0]);
        return 2;
    }
    mrc::fuzz::Target target = nullptr;
    for (const auto& t : mrc::fuzz::kTargets)
        if (std::strcmp(t.name, argv[1]) == 0) target = t.run;
    if (!target) {
        std::fprintf(stderr, "unknown target '%s'\n", argv[1]);
        return 2;
    }
    std::vector<std::filesystem::path> inputs;
    for (int i = 2; i < argc; ++i) {
        const std::filesystem::path path(argv[i]);
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(path, ec))
                if (entry.is_regular_file()) inputs.push_back(entry.path());
        } else if (std::filesystem::is_regular_file(path, ec)) {
            inputs.push_back(path);
        }
    }
    std::sort(inputs.begin(), inputs.end());
    for (const auto& input : inputs) {
        std::ifstream in(input, std::ios::binary);
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
        target(bytes.data(), bytes.size());
    }
    std::printf("%s: %zu inputs replayed, none crashed\n", argv[1], inputs.size());
    return inputs.empty() ? 1 : 0;
}
