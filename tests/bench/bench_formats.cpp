// Format speed and memory, each against a baseline measured in the same run (the Formats issue):
//  - INRIA PLY, 1 M splats at SH3 (248 MB), parsed from the page cache vs a one-thread memcpy of
//    the same bytes; peak heap vs the decoded arrays. Also the whole io::load of that file.
//  - SPZ v4, 1 M splats: decode vs ZSTD's own decompression of the same streams plus one pass
//    writing the output arrays.
//  - OBJ mesh (MRC_BENCH_OBJ_VERTICES, default 5 M vertices): peak heap vs the loaded mesh.
// Run: ./mrc bench (files are generated once in $TMPDIR).
#include "mrc/io/compression.h"
#include "mrc/io/load.h"
#include "mrc/io/ply_formats.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/mapped_file.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

#include "heap_accounting.h"

namespace {

std::string tempFile(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

mrc::GaussianCloud syntheticSplats(std::size_t n, int degree) {
    mrc::GaussianCloud g;
    g.resize(n, degree);
    for (std::size_t i = 0; i < n; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        for (int k = 0; k < 3; ++k) {
            g.means[3 * i + k] = 5.0f * std::sin(13.0f * t + static_cast<float>(k));
            g.log_scales[3 * i + k] = -4.0f - static_cast<float>(k) * t;
            g.sh_dc[3 * i + k] = std::cos(7.0f * t + static_cast<float>(k));
        }
        const Eigen::Quaternionf q(Eigen::AngleAxisf(9.0f * t, Eigen::Vector3f(1, 2, 3).normalized()));
        g.rotations[4 * i] = q.w();
        g.rotations[4 * i + 1] = q.x();
        g.rotations[4 * i + 2] = q.y();
        g.rotations[4 * i + 3] = q.z();
        g.opacity_logits[i] = 3.0f * std::sin(t * 31.0f);
    }
    for (std::size_t i = 0; i < g.sh_rest.size(); ++i) g.sh_rest[i] = 0.3f * std::sin(0.001f * static_cast<float>(i));
    return g;
}

const std::string& plyFile() {
    static const std::string path = [] {
        const std::string p = tempFile("mrc_bench_1M_sh3.ply");
        if (!std::filesystem::exists(p)) mrc::io::writePlyGaussians(p, syntheticSplats(1'000'000, 3));
        return p;
    }();
    return path;
}

const std::string& spzFile() {
    static const std::string path = [] {
        const std::string p = tempFile("mrc_bench_1M_sh3.spz");
        if (!std::filesystem::exists(p)) mrc::io::writeSpz(p, syntheticSplats(1'000'000, 3));
        return p;
    }();
    return path;
}

void BM_PlyMemcpyBaseline(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    std::vector<std::uint8_t> copy(file.size());
    std::memcpy(copy.data(), file.data(), file.size());  // fault both sides in
    for (auto _ : state) {
        std::memcpy(copy.data(), file.data(), file.size());
        benchmark::DoNotOptimize(copy.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

// The same copy into freshly allocated memory, as any loader must: the allocation's page faults
// are part of loading a file.
void BM_PlyMemcpyFreshBaseline(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    for (auto _ : state) {
        mrc::HugePageAllocator<std::uint8_t> allocator;
        std::uint8_t* copy = allocator.allocate(file.size());
        std::memcpy(copy, file.data(), file.size());
        benchmark::DoNotOptimize(copy);
        benchmark::ClobberMemory();
        allocator.deallocate(copy, file.size());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

void BM_PlyParseInria1M(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    double peak_ratio = 0.0;
    for (auto _ : state) {
        const std::size_t before = g_current.load();
        g_peak.store(before);
        mrc::io::ReadReport report;
        auto cloud = mrc::io::readPlyGaussians(file.bytes(), file.path(), report);
        benchmark::DoNotOptimize(cloud.means.data());
        peak_ratio = static_cast<double>(g_peak.load() - before) / static_cast<double>(cloud.memoryBytes());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
    state.counters["peak_heap_over_arrays"] = peak_ratio;
}

// The ratio itself, from pairs measured back to back: a warm one-thread memcpy of the file, then
// a parse of it, 30 times. This VM's memory bandwidth drifts by a third within minutes, so two
// benchmarks run a few seconds apart can disagree on the ratio more than any change does.
void BM_PlyParseOverMemcpyPaired(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    std::vector<std::uint8_t> copy(file.size());
    std::memcpy(copy.data(), file.data(), file.size());  // fault both sides in
    std::vector<double> ratios;
    for (auto _ : state) {
        for (int pair = 0; pair < 30; ++pair) {
            const auto c0 = std::chrono::steady_clock::now();
            std::memcpy(copy.data(), file.data(), file.size());
            benchmark::ClobberMemory();
            const auto p0 = std::chrono::steady_clock::now();
            mrc::io::ReadReport report;
            auto cloud = mrc::io::readPlyGaussians(file.bytes(), file.path(), report);
            benchmark::DoNotOptimize(cloud.means.data());
            const auto p1 = std::chrono::steady_clock::now();
            ratios.push_back(std::chrono::duration<double>(p0 - c0).count() / std::chrono::duration<double>(p1 - p0).count());
        }
    }
    std::sort(ratios.begin(), ratios.end());
    state.counters["speed_over_memcpy_median"] = ratios[ratios.size() / 2];
    state.counters["speed_over_memcpy_p10"] = ratios[ratios.size() / 10];
    state.counters["speed_over_memcpy_p90"] = ratios[ratios.size() * 9 / 10];
}

// The whole load as a user gets it: io::load(path), which maps the file, sniffs the format and,
// for a large binary PLY, reads the records in chunks instead of faulting in the mapping.
void BM_PlyLoadInria1M(benchmark::State& state) {
    const std::string& path = plyFile();
    double peak_ratio = 0.0;
    for (auto _ : state) {
        const std::size_t before = g_current.load();
        g_peak.store(before);
        mrc::io::LoadResult loaded = mrc::io::load(path);
        const auto& cloud = std::get<mrc::GaussianCloud>(loaded.data);
        benchmark::DoNotOptimize(cloud.means.data());
        peak_ratio = static_cast<double>(g_peak.load() - before) / static_cast<double>(cloud.memoryBytes());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * std::filesystem::file_size(path)));
    state.counters["peak_heap_over_arrays"] = peak_ratio;
}

// ZSTD alone on the file's streams, plus writing every output array once.
void BM_SpzZstdBaseline(benchmark::State& state) {
    const mrc::MappedFile file(spzFile());
    const std::uint8_t* d = file.data();
    std::uint8_t streams;
    std::uint32_t toc;
    std::memcpy(&streams, d + 15, 1);
    std::memcpy(&toc, d + 16, 4);
    std::uint32_t n;
    std::memcpy(&n, d + 8, 4);
    for (auto _ : state) {
        std::size_t offset = toc + 16u * streams;
        for (int s = 0; s < streams; ++s) {
            std::uint64_t compressed, raw;
            std::memcpy(&compressed, d + toc + 16 * s, 8);
            std::memcpy(&raw, d + toc + 16 * s + 8, 8);
            auto out = mrc::io::zstdDecompress({d + offset, compressed}, raw, file.path(), offset);
            benchmark::DoNotOptimize(out.data());
            offset += compressed;
        }
        mrc::GaussianCloud g;
        g.resize(n, 3);  // value-initialises every array: one pass writing them
        benchmark::DoNotOptimize(g.means.data());
    }
}

void BM_SpzDecodeV4_1M(benchmark::State& state) {
    const mrc::MappedFile file(spzFile());
    for (auto _ : state) {
        mrc::io::ReadReport report;
        auto cloud = mrc::io::readSpz(file.bytes(), file.path(), report);
        benchmark::DoNotOptimize(cloud.means.data());
    }
}

// A grid mesh written as OBJ with positions, UVs and normals per vertex, triangles as v/vt/vn.
const std::string& objFile() {
    static const std::string path = [] {
        const char* env = std::getenv("MRC_BENCH_OBJ_VERTICES");
        const std::size_t wanted = env ? std::strtoull(env, nullptr, 10) : 5'000'000;
        const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(wanted))));
        const std::string p = tempFile("mrc_bench_grid_" + std::to_string(side) + ".obj");
        if (std::filesystem::exists(p)) return p;
        std::ofstream out(p);
        char line[128];
        for (std::size_t y = 0; y < side; ++y)
            for (std::size_t x = 0; x < side; ++x) {
                const double h = 0.05 * std::sin(0.01 * static_cast<double>(x)) * std::cos(0.013 * static_cast<double>(y));
                out.write(line, std::snprintf(line, sizeof line, "v %.5f %.5f %.5f\nvt %.5f %.5f\nvn 0 0 1\n",
                                              0.001 * static_cast<double>(x), 0.001 * static_cast<double>(y), h,
                                              static_cast<double>(x) / static_cast<double>(side),
                                              static_cast<double>(y) / static_cast<double>(side)));
            }
        for (std::size_t y = 0; y + 1 < side; ++y)
            for (std::size_t x = 0; x + 1 < side; ++x) {
                const std::size_t a = y * side + x + 1, b = a + 1, c = a + side, d = c + 1;
                out.write(line, std::snprintf(line, sizeof line, "f %zu/%zu/%zu %zu/%zu/%zu %zu/%zu/%zu\n", a, a, a, b, b, b,
                                              d, d, d));
                out.write(line, std::snprintf(line, sizeof line, "f %zu/%zu/%zu %zu/%zu/%zu %zu/%zu/%zu\n", a, a, a, d, d, d,
                                              c, c, c));
            }
        return p;
    }();
    return path;
}

void BM_ObjMeshLoad(benchmark::State& state) {
    const std::string& path = objFile();
    double peak_ratio = 0.0, vertices = 0.0;
    for (auto _ : state) {
        const std::size_t before = g_current.load();
        g_peak.store(before);
        mrc::io::LoadResult loaded = mrc::io::load(path);
        const auto& mesh = std::get<mrc::TriangleMesh>(loaded.data);
        peak_ratio = static_cast<double>(g_peak.load() - before) / static_cast<double>(mesh.memoryBytes());
        vertices = static_cast<double>(mesh.vertexCount());
    }
    state.counters["peak_heap_over_mesh"] = peak_ratio;
    state.counters["vertices"] = vertices;
}

}  // namespace

BENCHMARK(BM_PlyMemcpyBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyMemcpyFreshBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyParseInria1M)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyLoadInria1M)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyParseOverMemcpyPaired)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SpzZstdBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SpzDecodeV4_1M)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ObjMeshLoad)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
