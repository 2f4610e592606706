// Renderer speed: the CPU depth sort of 1 M keys (against std::stable_sort in the same run), the
// upload of 1 M splats, and frame times on whatever GL the headless context finds (llvmpipe here).
#include "mrc/io/load.h"
#include "mrc/render/cpu_rasterizer.h"
#include "mrc/render/gl_context.h"
#include "mrc/render/renderer.h"
#include "mrc/render/sort.h"
#include "mrc/util/random.h"

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <execution>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <numeric>

using namespace mrc;
using namespace mrc::render;

namespace {

std::vector<std::uint32_t> depthKeys(std::size_t n) {
    Random random(1);
    std::vector<std::uint32_t> keys(n);
    for (auto& k : keys) k = backToFrontKey(static_cast<float>(random.uniform(0.1, 30.0)));
    return keys;
}

GaussianCloud randomCloud(std::size_t n) {
    GaussianCloud g;
    g.resize(n, 3);
    Random random(2);
    for (std::size_t i = 0; i < n; ++i)
        g.setSplat(i, {random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-6, -2)}, Eigen::Quaterniond::UnitRandom(),
                   {random.uniform(0.002, 0.02), random.uniform(0.002, 0.02), random.uniform(0.0005, 0.02)}, random.uniform(0.1, 0.9),
                   {random.uniform(), random.uniform(), random.uniform()});
    for (float& c : g.sh_rest) c = static_cast<float>(random.normal(0, 0.1));
    return g;
}

// The shared biker scene and its automatic view; false (and the benchmark skipped) when absent.
bool loadBiker(benchmark::State& state, GaussianCloud& cloud, View& view) {
    const std::string path = "../shared/data/gaussians/biker.spz";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("../shared/data/gaussians/biker.spz not found (run from the repository root)");
        return false;
    }
    cloud = std::get<GaussianCloud>(io::load(path).data);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < cloud.size(); ++i) bounds.extend(cloud.mean(i).cast<double>());
    view = autoView(bounds, 640, 480, Eigen::Vector3d(0, -1, 0));
    return true;
}

HeadlessGlContext& gl() {
    static HeadlessGlContext context;
    return context;
}

void BM_RadixSort1M(benchmark::State& state) {
    const auto keys = depthKeys(1 << 20);
    std::vector<std::uint32_t> order;
    RadixSorter sorter;  // as the renderer holds one per object
    for (auto _ : state) {
        sorter.sort(keys, order);
        benchmark::DoNotOptimize(order.data());
    }
}
BENCHMARK(BM_RadixSort1M)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same keys' order by a standard sort: `sort(begin, end, less)`, serial or parallel.
template <typename Sort>
void stableSortBaseline(benchmark::State& state, Sort sort) {
    const auto keys = depthKeys(1 << 20);
    std::vector<std::uint32_t> order(keys.size());
    for (auto _ : state) {
        std::iota(order.begin(), order.end(), 0u);
        sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
        benchmark::DoNotOptimize(order.data());
    }
}

void BM_StdStableSort1M_Baseline(benchmark::State& state) {
    stableSortBaseline(state, [](auto begin, auto end, auto less) { std::stable_sort(begin, end, less); });
}
BENCHMARK(BM_StdStableSort1M_Baseline)->Unit(benchmark::kMillisecond)->UseRealTime();

// Like for like: ours on one thread against the serial std::stable_sort above (same-thread ratio),
// and the standard library's parallel stable sort (TBB backend) against ours on every core
// (all-cores ratio). The radix sort alone splits into 16 parallel chunks.
void BM_RadixSort1M_OneThread(benchmark::State& state) {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    BM_RadixSort1M(state);
}
BENCHMARK(BM_RadixSort1M_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StdStableSortParallel1M_Baseline(benchmark::State& state) {
    stableSortBaseline(state, [](auto begin, auto end, auto less) { std::stable_sort(std::execution::par, begin, end, less); });
}
BENCHMARK(BM_StdStableSortParallel1M_Baseline)->Unit(benchmark::kMillisecond)->UseRealTime();

// The compute-shader bitonic sort of 1 M splats (keys included), as Auto would time it.
void BM_GpuSort1M(benchmark::State& state) {
    const GaussianCloud cloud = randomCloud(1 << 20);
    gl().makeCurrent();
    Renderer renderer;
    if (!renderer.hasGpuSort()) {
        state.SkipWithError("no compute shaders");
        return;
    }
    renderer.setSortBackend(SortBackend::Gpu);
    renderer.upload(cloud);
    View view;
    view.viewport = {0, 0, 8, 8};  // a tiny image: the sort dominates
    view.projection = perspective(60, 1, 0.1, 100);
    int frame = 0;
    for (auto _ : state) {
        view.view = Eigen::Affine3d(Eigen::AngleAxisd(0.001 * ++frame, Eigen::Vector3d::UnitY())).matrix();
        renderer.renderToImage(view);
        state.SetIterationTime(renderer.lastFrame().sort_ms / 1000.0);
    }
    state.SetLabel(gl().renderer());
}
BENCHMARK(BM_GpuSort1M)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);

// Upload of 1 M SH-3 splats; range(0) = 1 shares the cloud (as the studio's scene assets are),
// 0 copies it.
void BM_Upload1MSplats(benchmark::State& state) {
    const auto cloud = std::make_shared<const GaussianCloud>(randomCloud(1 << 20));
    const bool shared = state.range(0) == 1;
    gl().makeCurrent();
    Renderer renderer;
    double first_ms = -1.0;  // the first upload in the process meets fresh memory (first-touch page faults)
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        const ObjectId id = shared ? renderer.upload(cloud) : renderer.upload(*cloud);
        glFinish();
        if (first_ms < 0) first_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        state.PauseTiming();
        renderer.remove(id);
        state.ResumeTiming();
    }
    state.counters["first_ms"] = first_ms;
    state.SetLabel(shared ? "shared" : "copied");
}
BENCHMARK(BM_Upload1MSplats)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The floor under the upload on this machine: writing as many bytes into fresh GL buffers as the
// upload of 1 M SH-3 splats creates (64 B packed + 180 B of SH + 4 B of order per splat). With
// llvmpipe on a VM, first-touch page faults of fresh memory dominate both.
void BM_FreshGlBuffers1MSplats_Baseline(benchmark::State& state) {
    gl().makeCurrent();
    const std::size_t splats = 1 << 20;
    for (auto _ : state) {
        GLuint buffers[3];
        glCreateBuffers(3, buffers);
        const std::size_t bytes[3] = {splats * 64, splats * 180, splats * 4};
        for (int k = 0; k < 3; ++k) {
            glNamedBufferStorage(buffers[k], static_cast<GLsizeiptr>(bytes[k]), nullptr, GL_MAP_WRITE_BIT);
            void* p = glMapNamedBufferRange(buffers[k], 0, static_cast<GLsizeiptr>(bytes[k]), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
            std::memset(p, 1, bytes[k]);
            glUnmapNamedBuffer(buffers[k]);
        }
        glFinish();
        state.PauseTiming();
        glDeleteBuffers(3, buffers);
        state.ResumeTiming();
    }
}
BENCHMARK(BM_FreshGlBuffers1MSplats_Baseline)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_BikerFrame640x480(benchmark::State& state) {
    GaussianCloud cloud;
    View view;
    if (!loadBiker(state, cloud, view)) return;
    gl().makeCurrent();
    Renderer renderer;
    renderer.upload(cloud);
    int frame = 0;
    for (auto _ : state) {
        // Orbit a little every frame so that each frame sorts, as when the user drags the view.
        view.view = view.view * Eigen::Affine3d(Eigen::AngleAxisd(0.002 * (++frame % 2 ? 1 : -1), Eigen::Vector3d::UnitY())).matrix();
        benchmark::DoNotOptimize(renderer.renderToImage(view).rgba.data());
    }
    state.SetLabel(gl().renderer());
}
BENCHMARK(BM_BikerFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_BikerCpuReference640x480(benchmark::State& state) {
    GaussianCloud cloud;
    View view;
    if (!loadBiker(state, cloud, view)) return;
    for (auto _ : state) benchmark::DoNotOptimize(renderSplatsCpu(cloud, Eigen::Matrix4d::Identity(), view).rgba.data());
}
BENCHMARK(BM_BikerCpuReference640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
