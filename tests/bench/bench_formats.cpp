// Format speed and memory, each against a baseline measured in the same run (the Formats issue):
//  - INRIA PLY, 1 M splats at SH3 (248 MB), parsed from the page cache vs a one-thread memcpy of
//    the same bytes, as a first load (into fresh memory) and again (into retained blocks); peak
//    heap vs the decoded arrays. Also the whole io::load of that file.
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
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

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

// memcpy in 8 MiB blocks over every core (TBB), the all-cores baseline.
void parallelCopy(std::uint8_t* to, const std::uint8_t* from, std::size_t bytes) {
    constexpr std::size_t kBlock = 8u << 20;
    tbb::parallel_for(std::size_t(0), (bytes + kBlock - 1) / kBlock, [&](std::size_t b) {
        const std::size_t begin = b * kBlock, end = std::min(bytes, begin + kBlock);
        std::memcpy(to + begin, from + begin, end - begin);
    });
}

// The parse uses every core (TBB); a one-thread memcpy is not like for like. So the parse on one
// thread, against the one-thread memcpy above (same-thread ratio), and a memcpy split over every
// core, against the parse as it runs (all-cores ratio). Both into touched memory.
void BM_PlyMemcpyAllCoresBaseline(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    std::vector<std::uint8_t> copy(file.size());
    std::memcpy(copy.data(), file.data(), file.size());
    for (auto _ : state) {
        parallelCopy(copy.data(), file.data(), file.size());
        benchmark::DoNotOptimize(copy.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

// While one is alive, freed large arrays go straight back to the system: every parse then writes
// fresh pages the kernel must zero first, as the first load in a process does.
struct NoRetainedBlocks : mrc::LargeBlockRetentionScope {
    NoRetainedBlocks() : LargeBlockRetentionScope(0) {}
};

// The same copy into freshly allocated memory, as a first load must: the allocation's page faults
// and the kernel's zeroing of each new page are part of it.
void BM_PlyMemcpyFreshBaseline(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    const NoRetainedBlocks fresh;
    for (auto _ : state) {
        std::uint8_t* copy = static_cast<std::uint8_t*>(mrc::allocateLargeBlock(file.size()));
        std::memcpy(copy, file.data(), file.size());
        benchmark::DoNotOptimize(copy);
        benchmark::ClobberMemory();
        mrc::freeLargeBlock(copy, file.size());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

mrc::GaussianCloud parsePly(const mrc::MappedFile& file) {
    mrc::io::ReadReport report;
    return mrc::io::readPlyGaussians(file.bytes(), file.path(), report);
}

// A first load: into fresh memory, and its peak heap over the decoded arrays.
void BM_PlyParseInria1M(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    const NoRetainedBlocks fresh;
    double peak_ratio = 0.0;
    for (auto _ : state) {
        const std::size_t before = startPeakMeasurement();
        auto cloud = parsePly(file);
        benchmark::DoNotOptimize(cloud.means.data());
        peak_ratio = static_cast<double>(g_peak.load() - before) / static_cast<double>(cloud.memoryBytes());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
    state.counters["peak_heap_over_arrays"] = peak_ratio;
}

// A load again (the same file, or one with as many splats): into the previous cloud's retained
// blocks, already paged in, like the memcpy baseline's destination.
void BM_PlyParseInria1MAgain(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    benchmark::DoNotOptimize(parsePly(file).means.data());  // its blocks are retained
    for (auto _ : state) {
        auto cloud = parsePly(file);
        benchmark::DoNotOptimize(cloud.means.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

void BM_PlyParseInria1M_OneThread(benchmark::State& state) {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    BM_PlyParseInria1M(state);
}

// The fresh-memory copy split over every core, against the first load as it runs.
void BM_PlyMemcpyFreshAllCoresBaseline(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    const NoRetainedBlocks fresh;
    for (auto _ : state) {
        std::uint8_t* copy = static_cast<std::uint8_t*>(mrc::allocateLargeBlock(file.size()));
        parallelCopy(copy, file.data(), file.size());
        benchmark::DoNotOptimize(copy);
        benchmark::ClobberMemory();
        mrc::freeLargeBlock(copy, file.size());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * file.size()));
}

void BM_PlyParseInria1MAgain_OneThread(benchmark::State& state) {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    BM_PlyParseInria1MAgain(state);
}

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The ratios themselves, from triples measured back to back, 30 times: a one-thread memcpy of the
// file into touched memory (the second of two in a row), a first parse (into fresh memory) and a
// parse again (into retained blocks). This VM's memory bandwidth drifts by a third within minutes,
// so benchmarks run a few seconds apart can disagree on a ratio more than any change does.
void BM_PlyParseOverMemcpyPaired(benchmark::State& state) {
    const mrc::MappedFile file(plyFile());
    std::vector<std::uint8_t> copy(file.size());
    std::memcpy(copy.data(), file.data(), file.size());  // fault both sides in
    std::vector<double> first_ratios, again_ratios, memcpy_ms, first_ms, again_ms;
    for (auto _ : state) {
        for (int triple = 0; triple < 30; ++triple) {
            // Copied twice, the second timed: after a parse the first runs 30-60 % slower (caches
            // and TLB cold), which would flatter the ratios.
            std::memcpy(copy.data(), file.data(), file.size());
            benchmark::ClobberMemory();
            const auto c0 = std::chrono::steady_clock::now();
            std::memcpy(copy.data(), file.data(), file.size());
            benchmark::ClobberMemory();
            memcpy_ms.push_back(millisecondsSince(c0));
            mrc::releaseRetainedLargeBlocks();
            {
                const auto p0 = std::chrono::steady_clock::now();
                auto cloud = parsePly(file);
                benchmark::DoNotOptimize(cloud.means.data());
                first_ms.push_back(millisecondsSince(p0));
            }
            {
                const auto p0 = std::chrono::steady_clock::now();
                auto cloud = parsePly(file);
                benchmark::DoNotOptimize(cloud.means.data());
                again_ms.push_back(millisecondsSince(p0));
            }
            first_ratios.push_back(memcpy_ms.back() / first_ms.back());
            again_ratios.push_back(memcpy_ms.back() / again_ms.back());
        }
    }
    for (auto* v : {&first_ratios, &again_ratios, &memcpy_ms, &first_ms, &again_ms}) std::sort(v->begin(), v->end());
    auto median = [](const std::vector<double>& v) { return v[v.size() / 2]; };
    state.counters["memcpy_ms_median"] = median(memcpy_ms);
    state.counters["first_ms_median"] = median(first_ms);
    state.counters["again_ms_median"] = median(again_ms);
    state.counters["first_over_memcpy_median"] = median(first_ratios);
    state.counters["first_over_memcpy_p10"] = first_ratios[first_ratios.size() / 10];
    state.counters["again_over_memcpy_median"] = median(again_ratios);
    state.counters["again_over_memcpy_p10"] = again_ratios[again_ratios.size() / 10];
}

// The whole load as a user gets it: io::load(path), which maps the file, sniffs the format and,
// for a large binary PLY, reads the records in chunks instead of faulting in the mapping.
void BM_PlyLoadInria1M(benchmark::State& state) {
    const std::string& path = plyFile();
    double peak_ratio = 0.0;
    const NoRetainedBlocks fresh;
    for (auto _ : state) {
        const std::size_t before = startPeakMeasurement();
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
    const NoRetainedBlocks fresh;  // as a first load, like the decode below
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
    const NoRetainedBlocks fresh;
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
    const NoRetainedBlocks fresh;
    for (auto _ : state) {
        const std::size_t before = startPeakMeasurement();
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
BENCHMARK(BM_PlyParseInria1MAgain)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyParseInria1MAgain_OneThread)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyParseInria1M_OneThread)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyMemcpyFreshAllCoresBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyMemcpyAllCoresBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyLoadInria1M)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlyParseOverMemcpyPaired)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SpzZstdBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SpzDecodeV4_1M)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ObjMeshLoad)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
