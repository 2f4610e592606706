// PLY parsing throughput against a plain memcpy of the same bytes (the Formats issue's baseline).
// Run: build/release/tests/bench/mrc_bench_ply (or ./mrc bench).
#include "mrc/io/ply_formats.h"
#include "mrc/util/mapped_file.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>

namespace {

const std::string& benchFile() {
    static const std::string path = [] {
        const std::string p = (std::filesystem::temp_directory_path() / "mrc_bench_splats.ply").string();
        mrc::GaussianCloud g;
        g.resize(200000, 3);
        for (std::size_t i = 0; i < g.size(); ++i) g.rotations[4 * i] = 1.0f;
        mrc::io::writePlyGaussians(p, g);
        return p;
    }();
    return path;
}

void BM_Memcpy(benchmark::State& state) {
    const mrc::MappedFile file(benchFile());
    std::vector<std::uint8_t> copy(file.size());
    for (auto _ : state) {
        std::memcpy(copy.data(), file.data(), file.size());
        benchmark::DoNotOptimize(copy.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

void BM_ParseInriaPly(benchmark::State& state) {
    const mrc::MappedFile file(benchFile());
    for (auto _ : state) {
        mrc::io::ReadReport report;
        auto cloud = mrc::io::readPlyGaussians(file.bytes(), file.path(), report);
        benchmark::DoNotOptimize(cloud.means.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

}  // namespace

BENCHMARK(BM_Memcpy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseInriaPly)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
