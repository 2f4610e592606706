#include "world.h"

#include "mrc/io/world_import.h"
#include "mrc/render/camera.h"
#include "mrc/render/renderer.h"

#include <limits>
#include <span>
#include <stdexcept>
#include <variant>

namespace mrc::xrsim {

namespace {

// A room with a checkered floor and walls of different colours, so a viewer can tell where they
// look; its floor is the STAGE floor (y = 0).
TriangleMesh builtInRoom() {
    TriangleMesh mesh;
    auto quad = [&](Eigen::Vector3f a, Eigen::Vector3f b, Eigen::Vector3f c, Eigen::Vector3f d, Eigen::Vector3f rgb) {
        const auto base = static_cast<std::uint32_t>(mesh.vertexCount());
        for (const auto& v : {a, b, c, d}) {
            for (int i = 0; i < 3; ++i) mesh.vertices.push_back(v[i]);
            for (int i = 0; i < 3; ++i) mesh.colors.push_back(static_cast<std::uint8_t>(rgb[i] * 255.f));
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.faces.push_back(base + i);
    };
    const float x0 = -2.f, x1 = 2.f, z0 = -3.f, z1 = 2.f, top = 2.6f;
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 10; ++k) {
            const float xa = x0 + i * 0.5f, za = z0 + k * 0.5f;
            const float shade = ((i + k) % 2) ? 0.55f : 0.35f;
            quad({xa, 0, za}, {xa, 0, za + 0.5f}, {xa + 0.5f, 0, za + 0.5f}, {xa + 0.5f, 0, za}, {shade, shade * 0.9f, shade * 0.8f});
        }
    quad({x0, 0, z0}, {x1, 0, z0}, {x1, top, z0}, {x0, top, z0}, {0.75f, 0.72f, 0.62f});  // front (-z)
    quad({x0, 0, z1}, {x0, top, z1}, {x1, top, z1}, {x1, 0, z1}, {0.55f, 0.6f, 0.7f});    // back
    quad({x0, 0, z0}, {x0, top, z0}, {x0, top, z1}, {x0, 0, z1}, {0.7f, 0.55f, 0.5f});    // left
    quad({x1, 0, z0}, {x1, 0, z1}, {x1, top, z1}, {x1, top, z0}, {0.5f, 0.65f, 0.55f});   // right
    quad({x0, top, z0}, {x0, top, z1}, {x1, top, z1}, {x1, top, z0}, {0.85f, 0.85f, 0.85f});  // ceiling
    mesh.computeVertexNormals();
    return mesh;
}

}  // namespace

PassthroughWorld::PassthroughWorld(const std::filesystem::path& scene, const std::vector<std::string>& read_options,
                                   std::uint32_t w, std::uint32_t h)
    : width(w), height(h) {
    renderer = std::make_unique<render::Renderer>();
    if (scene.empty()) {
        renderer->upload(builtInRoom());
        description = "the built-in room";
    } else {
        io::LoadResult loaded;
        try {
            loaded = io::loadIntoWorld(scene.string(), io::loadOptionsFromText(scene.string(), read_options));
        } catch (const std::exception& e) {
            throw std::runtime_error(std::string("the real-world scene (MRC_XR_SIM_WORLD): ") + e.what());  // e names the file
        }
        std::visit([&](const auto& data) { renderer->upload(data); }, loaded.data);
        description = scene.filename().string() + " (" + loaded.format + ")";
    }
    for (int eye : {0, 1}) {
        glGenTextures(1, &colour[eye]);
        glBindTexture(GL_TEXTURE_2D, colour[eye]);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_SRGB8_ALPHA8, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glGenTextures(1, &depth[eye]);
        glBindTexture(GL_TEXTURE_2D, depth[eye]);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
        glGenFramebuffers(1, &fbo[eye]);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo[eye]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour[eye], 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth[eye], 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("the passthrough camera target is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

PassthroughWorld::~PassthroughWorld() {
    renderer.reset();
    if (depth_fbo) {
        glDeleteFramebuffers(1, &depth_fbo);
        glDeleteTextures(1, &depth_colour);
        glDeleteTextures(1, &depth_target);
    }
    glDeleteFramebuffers(2, fbo.data());
    glDeleteTextures(2, colour.data());
    glDeleteTextures(2, depth.data());
}

std::array<GLuint, 2> PassthroughWorld::render(const std::array<EyeView, 2>& eyes) {
    for (int eye : {0, 1}) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo[eye]);
        // Values are written as they come (sRGB-encoded colours) and decoded when sampled.
        glDisable(GL_FRAMEBUFFER_SRGB);
        glViewport(0, 0, static_cast<GLsizei>(width), static_cast<GLsizei>(height));
        glClearColor(0.18f, 0.18f, 0.2f, 1.f);  // what the cameras see beyond the scanned room
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        render::View view;
        view.view = eyes[eye].eye_in_stage.inverse().matrix();
        const XrFovf& f = eyes[eye].fov;
        view.projection = render::perspectiveFromFov(f.angleLeft, f.angleRight, f.angleDown, f.angleUp, 0.05, 100.0);
        view.viewport = {0, 0, static_cast<int>(width), static_cast<int>(height)};
        renderer->render(std::span<const render::View>(&view, 1));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return colour;
}

std::vector<float> PassthroughWorld::eyeDepth(const EyeView& eye, std::uint32_t w, std::uint32_t h) {
    constexpr double kNear = 0.05, kFar = 100.0;
    if (depth_width != w || depth_height != h) {
        if (depth_fbo) {
            glDeleteFramebuffers(1, &depth_fbo);
            glDeleteTextures(1, &depth_colour);
            glDeleteTextures(1, &depth_target);
        }
        glGenTextures(1, &depth_colour);
        glBindTexture(GL_TEXTURE_2D, depth_colour);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
        glGenTextures(1, &depth_target);
        glBindTexture(GL_TEXTURE_2D, depth_target);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
        glGenFramebuffers(1, &depth_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, depth_fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, depth_colour, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_target, 0);
        depth_width = w;
        depth_height = h;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, depth_fbo);
    glViewport(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    render::View view;
    view.view = eye.eye_in_stage.inverse().matrix();
    const XrFovf& f = eye.fov;
    view.projection = render::perspectiveFromFov(f.angleLeft, f.angleRight, f.angleDown, f.angleUp, kNear, kFar);
    view.viewport = {0, 0, static_cast<int>(w), static_cast<int>(h)};
    renderer->render(std::span<const render::View>(&view, 1));
    std::vector<float> window(static_cast<std::size_t>(w) * h);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_DEPTH_COMPONENT, GL_FLOAT, window.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (float& d : window) {  // window depth -> eye-space distance along -z
        if (d >= 1.f) {
            d = std::numeric_limits<float>::infinity();
            continue;
        }
        const double ndc = 2.0 * d - 1.0;
        d = static_cast<float>(2.0 * kNear * kFar / ((kFar + kNear) - ndc * (kFar - kNear)));
    }
    return window;
}

}  // namespace mrc::xrsim
