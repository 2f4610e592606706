// The simulator's speed, as ratios measured in one run (docs/headset-simulator.md, "Speed"):
//  - the compositor's time per frame at Quest 3's 2 x 2064 x 2208 with one projection layer,
//    GPU work included (MRC_XR_SIM_SYNC=1), against a plain GPU copy of the same pixels
//    (glCopyImageSubData of the application's image, finished) in the same process;
//  - the frame loop's rate, unpaced, for an application that submits no layers.
// Arguments are ignored (./mrc bench passes Google Benchmark's to every bench).
#include "xr_client.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

using namespace mrc::xrtest;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main() {
    SimulatorEnvironment env;
    env.profile = "quest-link";
    env.eye_size = "2064x2208";
    env.dir = std::filesystem::path(MRC_TEST_TMP_DIR) / "bench";
    env.apply();
    setenv("MRC_XR_SIM_SYNC", "1", 1);
    const int frames = 24;
    std::vector<double> copy_ms;
    std::uint32_t w = 0, h = 0;
    std::string renderer;
    {
        Client c(Graphics::Egl, {});
        renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        if (XR_FAILED(c.createSession()) || XR_FAILED(c.beginSession())) {
            std::fprintf(stderr, "bench: no session\n");
            return 1;
        }
        w = c.eye_width;
        h = c.eye_height;
        auto image = c.makeSwapchain(GL_RGBA8, 2 * w, h);
        c.paint(image, [&] {
            fillRect(0, 0, static_cast<int>(w), static_cast<int>(h), {200, 100, 50, 255});
            fillRect(static_cast<int>(w), 0, static_cast<int>(w), static_cast<int>(h), {50, 100, 200, 128});
        });
        std::array<XrCompositionLayerProjectionView, 2> views{};
        XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
        for (int i = 0; i < frames; ++i) {
            c.frame([&](const Client::Frame& f) {
                const auto located = c.locateViews(f.state.predictedDisplayTime, c.local);
                for (int eye : {0, 1}) {
                    views[eye] = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
                    views[eye].pose = located[eye].pose;
                    views[eye].fov = located[eye].fov;
                    views[eye].subImage.swapchain = image.handle;
                    views[eye].subImage.imageRect = {{static_cast<int>(eye * w), 0}, {static_cast<int>(w), static_cast<int>(h)}};
                }
                layer.space = c.local;
                layer.viewCount = 2;
                layer.views = views.data();
                layer.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;
                return std::vector<const XrCompositionLayerBaseHeader*>{reinterpret_cast<XrCompositionLayerBaseHeader*>(&layer)};
            });
        }
        // The baseline: the same 2 x 2064 x 2208 pixels copied on the GPU, finished, in the client's context.
        GLuint target = 0;
        glGenTextures(1, &target);
        glBindTexture(GL_TEXTURE_2D, target);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, static_cast<GLsizei>(2 * w), static_cast<GLsizei>(h));
        for (int i = 0; i < frames; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            glCopyImageSubData(image.images[0], GL_TEXTURE_2D, 0, 0, 0, 0, target, GL_TEXTURE_2D, 0, 0, 0, 0,
                               static_cast<GLsizei>(2 * w), static_cast<GLsizei>(h), 1);
            glFinish();
            copy_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        glDeleteTextures(1, &target);
    }
    std::vector<double> compose_ms;
    std::ifstream log(env.frameLog());
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_object() && j.value("kind", "") == "frame" && !j["layers"].empty() && j.value("frame", 0) >= 3)
            compose_ms.push_back(j.value("compose_ms", 0.0));
    }
    // The loop unpaced, the application submitting nothing.
    unsetenv("MRC_XR_SIM_SYNC");
    env.apply();
    double fps = 0.0;
    long loop_frames = 0;
    {
        Client c(Graphics::Egl, {});
        c.createSession();
        c.beginSession();
        const auto t0 = std::chrono::steady_clock::now();
        double seconds = 0.0;
        while (seconds < 2.0) {
            c.frame(nullptr);
            ++loop_frames;
            seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        glFinish();
        fps = loop_frames / seconds;
    }
    const double composite = median(compose_ms), copy = median(copy_ms);
    std::printf("headset simulator on %s\n", renderer.c_str());
    std::printf("  compositor, 2 x %ux%u, one projection layer: %.1f ms/frame (median of %zu, GPU work included)\n", w, h, composite,
                compose_ms.size());
    std::printf("  plain GPU copy of the same pixels:            %.1f ms (median of %zu)\n", copy, copy_ms.size());
    std::printf("  ratio compositor / copy:                       %.2f\n", copy > 0 ? composite / copy : 0.0);
    std::printf("  frame loop, unpaced, no layers:                %.1f frames/s (%ld frames)\n", fps, loop_frames);
    return compose_ms.empty() ? 1 : 0;
}
