#include "mrc/render/renderer.h"

#include "mrc/render/shaders.h"
#include "gl_geometry.h"
#include "gl_program.h"
#include "gl_target.h"
#include "mrc/render/sort.h"
#include "mrc/render/splat_math.h"
#include "mrc/util/bytes.h"
#include "mrc/util/error.h"
#include "splat_prepare.h"

#include <epoxy/gl.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace mrc::render {
namespace {

GLuint buffer(const void* data, std::size_t bytes) {
    GLuint b = 0;
    glCreateBuffers(1, &b);
    glNamedBufferData(b, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), bytes ? data : nullptr, GL_DYNAMIC_DRAW);
    return b;
}

// Bytes rounded up to whole 4 KiB pages, as pinned host memory is handed to GL.
std::size_t pageRounded(std::size_t bytes) { return (bytes + 4095) / 4096 * 4096; }

// A buffer object over host memory that GL reads in place (GL_AMD_pinned_memory); the memory
// must outlive it.
GLuint pinnedBuffer(const void* memory, std::size_t bytes) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, b);
    glBufferData(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, static_cast<GLsizeiptr>(bytes), memory, GL_STATIC_DRAW);
    glBindBuffer(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, 0);
    if (glGetError() != GL_NO_ERROR) {
        glDeleteBuffers(1, &b);
        throw Error("renderer: the driver refused pinned host memory for a splat buffer");
    }
    return b;
}

struct SplatObject {
    GLuint splats = 0, harmonics = 0, order = 0, scalars = 0, mask = 0;
    std::size_t count = 0;
    int sh_degree = 0;
    bool antialiased = false;
    std::shared_ptr<const GaussianCloud> cloud;  // kept: its means give the depth keys, its SH may be pinned
    ColourMode mode = ColourMode::Sh;
    float scalar_min = 0, scalar_max = 1, dim_opacity = 0.1f, opacity = 1.0f;
    Eigen::Vector3f highlight{0.9f, 0.15f, 0.1f};
    Eigen::Vector3f tint{0.85f, 0.55f, 0.2f};
    int mask_mode = 0;
    // The last sort: for which centre-eye model-view, and how many splats lie in front.
    Eigen::Matrix4f sorted_for = Eigen::Matrix4f::Zero();
    std::size_t draw_count = 0;
    std::vector<std::uint32_t> keys, sorted;
    RadixSorter sorter;
    GLuint gpu_keys = 0;                 // the GPU sort's keys, padded to a power of two
    std::size_t padded = 0;              // entries of `order` (and gpu_keys): a power of two >= count
    std::optional<SortBackend> chosen;   // Auto's pick for this object
    LargeArray<std::uint32_t> pinned_packed;  // what the pinned splat buffer reads; empty when copied into GL

    void release() {
        const GLuint buffers[] = {splats, harmonics, order, scalars, mask, gpu_keys};
        glDeleteBuffers(6, buffers);
    }
};

}  // namespace

struct Renderer::Impl {
    struct Placement {
        Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
        bool visible = true;
        Layer layer = Layer::Reconstruction;
    };
    struct Mask {
        detail::GeometryObject mesh;  // positions, UVs and faces are what the mask pass reads
        GLuint texture = 0;
        float lambda = 0.0f;
        Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
    };
    detail::GlProgram splat_program{shaders::kSplatVertex, shaders::kSplatFragment, "splat"};
    detail::GlProgram geometry_program{shaders::kGeometryVertex, shaders::kGeometryFragment, "geometry"};
    detail::GlProgram mask_program{shaders::kMaskVertex, shaders::kMaskFragment, "mask"};
    detail::GlProgram composite_program{shaders::kCompositeVertex, shaders::kCompositeFragment, "composite"};
    GLuint vao = 0;  // empty: the splat shader reads SSBOs only
    std::map<ObjectId, SplatObject> splats;
    std::map<ObjectId, detail::GeometryObject> geometry;
    std::map<ObjectId, Placement> placements;  // of every object, either kind
    ObjectId next_id = 1;
    FrameStats stats;
    std::optional<Mask> mask;
    SortBackend sort_backend = SortBackend::Auto;
    bool pinned_memory = false;  // GL_AMD_pinned_memory
    std::unique_ptr<detail::GlProgram> key_program, bitonic_program;  // null without compute shaders
    detail::OffscreenTarget image_target;                     // renderToImage
    detail::OffscreenTarget reconstruction_target, revealed_target;
    detail::OffscreenTarget mask_target{GL_R32F, false};

    Placement& placement(ObjectId id) {
        const auto it = placements.find(id);
        if (it == placements.end()) throw ParameterError("renderer: no object " + std::to_string(id));
        return it->second;
    }
    SplatObject& splat(ObjectId id) {
        const auto it = splats.find(id);
        if (it == splats.end()) throw ParameterError("renderer: no splat object " + std::to_string(id));
        return it->second;
    }
    detail::GeometryObject& mesh(ObjectId id) {
        const auto it = geometry.find(id);
        if (it == geometry.end()) throw ParameterError("renderer: no mesh or point-cloud object " + std::to_string(id));
        return it->second;
    }
    ObjectId add() {
        placements.emplace(next_id, Placement{});
        return next_id++;
    }
    void sortIfNeeded(SplatObject& o, const Eigen::Matrix4f& model_view);
    void sortOnCpu(SplatObject& o, const Eigen::Matrix4f& model_view);
    void sortOnGpu(SplatObject& o, const Eigen::Matrix4f& model_view, std::size_t limit = SIZE_MAX);
    void drawLayer(std::span<const View> views, Layer layer);
    void drawThroughMask(std::span<const View> views);
    void releaseMask() {
        if (!mask) return;
        mask->mesh.release();
        glDeleteTextures(1, &mask->texture);
        mask.reset();
    }
};

Renderer::Renderer() {
    if (!epoxy_has_gl_extension("GL_ARB_shader_storage_buffer_object") && epoxy_gl_version() < 43)
        throw Error("renderer: the OpenGL context lacks shader storage buffers (needs GL 4.3)");
    impl_ = std::make_unique<Impl>();  // compiles the programs
    glCreateVertexArrays(1, &impl_->vao);
    impl_->pinned_memory = epoxy_has_gl_extension("GL_AMD_pinned_memory");
    if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_ARB_compute_shader")) {
        impl_->key_program = std::make_unique<detail::GlProgram>(shaders::kSortKeysCompute, "sort keys");
        impl_->bitonic_program = std::make_unique<detail::GlProgram>(shaders::kBitonicCompute, "bitonic sort");
    }
}

Renderer::~Renderer() {
    for (auto& [id, o] : impl_->splats) o.release();
    for (auto& [id, o] : impl_->geometry) o.release();
    impl_->releaseMask();
    for (detail::OffscreenTarget* t : {&impl_->image_target, &impl_->reconstruction_target, &impl_->revealed_target, &impl_->mask_target})
        t->release();
    glDeleteVertexArrays(1, &impl_->vao);
}

ObjectId Renderer::upload(const GaussianCloud& cloud) { return upload(std::make_shared<const GaussianCloud>(cloud)); }

ObjectId Renderer::upload(std::shared_ptr<const GaussianCloud> shared) {
    if (!shared) throw ParameterError("renderer: no cloud to upload");
    const GaussianCloud& cloud = *shared;
    cloud.validate();
    SplatObject o;
    o.cloud = std::move(shared);
    o.count = cloud.size();
    o.sh_degree = cloud.sh_degree;
    o.antialiased = cloud.antialiased;
    // 48 bytes per splat: mean, Σ (built once here, in the cloud's frame) and, as halves, the DC
    // colour and alpha. Where the context reads host memory in place (GL_AMD_pinned_memory:
    // llvmpipe, AMD) the object keeps the packed array and GL reads the cloud's SH bands where
    // they lie; elsewhere both are written into GL buffers.
    auto pack = [&](std::uint32_t* packed) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, o.count, 8192), [&](const auto& range) {
            for (std::size_t i = range.begin(); i < range.end(); ++i) {
                const Eigen::Matrix3f s = cloud.covariance(i);
                const float floats[9] = {cloud.means[3 * i], cloud.means[3 * i + 1], cloud.means[3 * i + 2], s(0, 0), s(0, 1),
                                         s(0, 2),           s(1, 1),                 s(1, 2),                 s(2, 2)};
                std::uint32_t* p = &packed[12 * i];
                std::memcpy(p, floats, 4 * 8);
                std::memcpy(p + 8, &floats[8], 4);
                p[9] = floatToHalf(cloud.sh_dc[3 * i]) | static_cast<std::uint32_t>(floatToHalf(cloud.sh_dc[3 * i + 1])) << 16;
                p[10] = floatToHalf(cloud.sh_dc[3 * i + 2]) | static_cast<std::uint32_t>(floatToHalf(cloud.alpha(i))) << 16;
                p[11] = 0;
            }
        });
    };
    const std::size_t packed_bytes = o.count * 12 * sizeof(std::uint32_t);
    if (impl_->pinned_memory && o.count) {
        o.pinned_packed.resize(pageRounded(packed_bytes) / sizeof(std::uint32_t));
        pack(o.pinned_packed.data());
        o.splats = pinnedBuffer(o.pinned_packed.data(), o.pinned_packed.size() * sizeof(std::uint32_t));
    } else {
        glCreateBuffers(1, &o.splats);
        glNamedBufferStorage(o.splats, static_cast<GLsizeiptr>(std::max<std::size_t>(packed_bytes, 16)), nullptr, GL_MAP_WRITE_BIT);
        if (o.count) {
            auto* packed = static_cast<std::uint32_t*>(
                glMapNamedBufferRange(o.splats, 0, static_cast<GLsizeiptr>(packed_bytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
            if (!packed) throw Error("renderer: cannot map the splat buffer (" + std::to_string(o.count) + " splats)");
            pack(packed);
            glUnmapNamedBuffer(o.splats);
        }
    }
    // A large FloatArray lies on 2 MiB boundaries and its allocation runs to the next one, so the
    // page-rounded range GL is given stays inside it.
    const auto& sh = cloud.sh_rest;
    const bool pin_sh = impl_->pinned_memory && sh.capacity() * sizeof(float) >= HugePageAllocator<float>::kThresholdBytes &&
                        reinterpret_cast<std::uintptr_t>(sh.data()) % 4096 == 0;
    o.harmonics = pin_sh ? pinnedBuffer(sh.data(), pageRounded(sh.size() * sizeof(float))) : buffer(sh.data(), sh.size() * sizeof(float));
    o.padded = std::bit_ceil(std::max<std::size_t>(o.count, 1));  // the GPU sort works on powers of two
    o.order = buffer(nullptr, o.padded * sizeof(std::uint32_t));
    o.scalars = buffer(nullptr, 16);
    o.mask = buffer(nullptr, 16);
    const ObjectId id = impl_->add();
    impl_->splats.emplace(id, std::move(o));
    return id;
}

ObjectId Renderer::upload(const TriangleMesh& mesh) {
    detail::GeometryObject o = detail::makeMeshObject(mesh);
    const ObjectId id = impl_->add();
    impl_->geometry.emplace(id, std::move(o));
    return id;
}

ObjectId Renderer::upload(const PointCloud& cloud) {
    detail::GeometryObject o = detail::makePointObject(cloud);
    const ObjectId id = impl_->add();
    impl_->geometry.emplace(id, std::move(o));
    return id;
}

void Renderer::remove(ObjectId id) {
    impl_->placement(id);  // throws for an unknown id
    if (const auto it = impl_->splats.find(id); it != impl_->splats.end()) {
        it->second.release();
        impl_->splats.erase(it);
    }
    if (const auto it = impl_->geometry.find(id); it != impl_->geometry.end()) {
        it->second.release();
        impl_->geometry.erase(it);
    }
    impl_->placements.erase(id);
}

void Renderer::setModelTransform(ObjectId id, const Eigen::Matrix4d& model_to_world) {
    if (!model_to_world.allFinite()) throw ParameterError("renderer: the model transform is not finite");
    impl_->placement(id).model = model_to_world;
}

void Renderer::setVisible(ObjectId id, bool visible) { impl_->placement(id).visible = visible; }

void Renderer::setStyle(ObjectId id, const GeometryStyle& style) { detail::setGeometryStyle(impl_->mesh(id), style); }

void Renderer::setStyle(ObjectId id, const SplatStyle& style) {
    SplatObject& o = impl_->splat(id);
    detail::checkStyle(o.count, style);
    o.mode = style.mode;
    o.scalar_min = style.scalar_min;
    o.scalar_max = style.scalar_max;
    o.tint = style.tint;
    o.dim_opacity = style.dim_opacity;
    o.opacity = style.opacity;
    o.highlight = style.highlight;
    if (style.mode == ColourMode::Scalar) {
        glDeleteBuffers(1, &o.scalars);
        o.scalars = buffer(style.scalar.data(), style.scalar.size() * sizeof(float));
    }
    o.mask_mode = 0;
    if (!style.mask.empty()) {
        std::vector<std::uint32_t> bits((o.count + 31) / 32, 0);
        for (std::size_t i = 0; i < o.count; ++i)
            if (style.mask[i]) bits[i >> 5] |= 1u << (i & 31);
        glDeleteBuffers(1, &o.mask);
        o.mask = buffer(bits.data(), bits.size() * sizeof(std::uint32_t));
        o.mask_mode = style.mask_effect == MaskEffect::Hide ? 1 : style.mask_effect == MaskEffect::Dim ? 2 : 3;
    }
}

void Renderer::Impl::sortIfNeeded(SplatObject& o, const Eigen::Matrix4f& model_view) {
    if (model_view == o.sorted_for) return;
    using Clock = std::chrono::steady_clock;
    SortBackend backend = sort_backend;
    if (backend == SortBackend::Auto && !key_program) backend = SortBackend::Cpu;
    if (backend == SortBackend::Auto && o.chosen) backend = *o.chosen;
    if (backend == SortBackend::Auto) {
        // First sort of this object: a GPU trial on at most 64 Ki splats, scaled by the bitonic
        // sort's n log² n to the full count (a full trial took ~1 s on llvmpipe for 1 M), against
        // the CPU sort of everything, which then provides this frame's order.
        const std::size_t trial = std::min<std::size_t>(o.padded, 65536);
        auto start = Clock::now();
        sortOnGpu(o, model_view, trial);
        glFinish();
        const auto cost = [](double n) { return n * std::log2(n) * std::log2(n); };
        const double gpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count() *
                              cost(static_cast<double>(o.padded)) / cost(static_cast<double>(std::max<std::size_t>(trial, 2)));
        start = Clock::now();
        sortOnCpu(o, model_view);
        const double cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        o.chosen = gpu_ms < cpu_ms ? SortBackend::Gpu : SortBackend::Cpu;
        stats.auto_gpu_estimate_ms = gpu_ms;
        stats.auto_cpu_ms = cpu_ms;
        stats.sort_ms += cpu_ms;
        backend = SortBackend::Cpu;  // its order is in the buffer now
    } else {
        const auto start = Clock::now();
        if (backend == SortBackend::Gpu) sortOnGpu(o, model_view);
        else sortOnCpu(o, model_view);
        stats.sort_ms += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }
    o.sorted_for = model_view;
    stats.sorted = true;
    stats.sort_backend = backend;
}

void Renderer::Impl::sortOnCpu(SplatObject& o, const Eigen::Matrix4f& model_view) {
    o.keys.resize(o.count);
    const Eigen::Vector4f row = model_view.row(2);  // eye z of a point: depth = -z
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, o.count, 16384), [&](const auto& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const float* m = &o.cloud->means[3 * i];
            const float depth = -(row.x() * m[0] + row.y() * m[1] + row.z() * m[2] + row.w());
            o.keys[i] = depth > kNearDepth ? backToFrontKey(depth) : 0xFFFFFFFFu;
        }
    });
    o.sorter.sort(o.keys, o.sorted);
    std::size_t count = o.count;
    while (count > 0 && o.keys[o.sorted[count - 1]] == 0xFFFFFFFFu) --count;
    o.draw_count = count;
    glNamedBufferSubData(o.order, 0, static_cast<GLsizeiptr>(count * sizeof(std::uint32_t)), o.sorted.data());
}

// Keys in a compute pass, then log2(n)(log2(n)+1)/2 bitonic merge passes over (key, index). The
// splats behind the eye sort last and are culled by the vertex shader, so all `count` are drawn.
void Renderer::Impl::sortOnGpu(SplatObject& o, const Eigen::Matrix4f& model_view, std::size_t limit) {
    const std::size_t padded = std::min(limit, o.padded);  // a power of two; below o.padded only for Auto's trial
    if (!o.gpu_keys) {
        glCreateBuffers(1, &o.gpu_keys);
        glNamedBufferStorage(o.gpu_keys, static_cast<GLsizeiptr>(o.padded * sizeof(std::uint32_t)), nullptr, 0);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, o.splats);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, o.order);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, o.gpu_keys);
    const auto groups = static_cast<GLuint>((padded + 255) / 256);
    glUseProgram(key_program->id());
    const Eigen::Vector4f row = model_view.row(2);
    glUniform4fv(key_program->uniform("u_depth_row"), 1, row.data());
    glUniform1ui(key_program->uniform("u_count"), static_cast<GLuint>(std::min(o.count, padded)));
    glUniform1ui(key_program->uniform("u_padded"), static_cast<GLuint>(padded));
    glDispatchCompute(groups, 1, 1);
    glUseProgram(bitonic_program->id());
    glUniform1ui(bitonic_program->uniform("u_padded"), static_cast<GLuint>(padded));
    const GLint k_location = bitonic_program->uniform("u_k"), j_location = bitonic_program->uniform("u_j");
    for (std::size_t k = 2; k <= padded; k <<= 1)
        for (std::size_t j = k >> 1; j > 0; j >>= 1) {
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
            glUniform1ui(k_location, static_cast<GLuint>(k));
            glUniform1ui(j_location, static_cast<GLuint>(j));
            glDispatchCompute(groups, 1, 1);
        }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    o.draw_count = o.count;
}

void Renderer::Impl::drawLayer(std::span<const View> views, Layer layer) {
    Impl& r = *this;
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    // 1. Opaque meshes and point clouds, with depth.
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(r.geometry_program.id());
    for (const auto& [id, o] : r.geometry) {
        const Impl::Placement& place = r.placements.at(id);
        if (!place.visible || place.layer != layer) continue;
        for (const View& v : views) {
            glViewport(v.viewport.x, v.viewport.y, v.viewport.width, v.viewport.height);
            detail::drawGeometry(o, r.geometry_program, v, place.model);
        }
    }

    // 2. Splats, back to front, tested against that depth but not writing it. The centre eye (the
    // first view's orientation at the mean eye position) orders them for all views.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const View& v : views) centre += v.eyePosition() / static_cast<double>(views.size());
    Eigen::Matrix4d centre_view = views[0].view;
    centre_view.block<3, 1>(0, 3) = -centre_view.topLeftCorner<3, 3>() * centre;
    detail::GlProgram& program = r.splat_program;
    glUseProgram(program.id());
    glBindVertexArray(r.vao);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (auto& [id, o] : r.splats) {
        const Impl::Placement& place = r.placements.at(id);
        if (!place.visible || place.layer != layer || o.count == 0) continue;
        r.sortIfNeeded(o, (centre_view * place.model).cast<float>());
        if (o.draw_count == 0) continue;
        glUseProgram(program.id());  // the GPU sort binds its own
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, o.splats);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, o.harmonics);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, o.order);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, o.scalars);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, o.mask);
        glUniform1i(program.uniform("u_sh_degree"), o.sh_degree);
        glUniform1i(program.uniform("u_colour_mode"), static_cast<int>(o.mode));
        glUniform1f(program.uniform("u_scalar_min"), o.scalar_min);
        glUniform1f(program.uniform("u_scalar_max"), o.scalar_max);
        glUniform3fv(program.uniform("u_tint"), 1, o.tint.data());
        glUniform1i(program.uniform("u_mask_mode"), o.mask_mode);
        glUniform1f(program.uniform("u_dim_opacity"), o.dim_opacity);
        glUniform1f(program.uniform("u_opacity"), o.opacity);
        glUniform3fv(program.uniform("u_highlight"), 1, o.highlight.data());
        glUniform1i(program.uniform("u_antialiased"), o.antialiased ? 1 : 0);
        const Eigen::Matrix4d model_inverse = place.model.inverse();
        for (const View& v : views) {
            glViewport(v.viewport.x, v.viewport.y, v.viewport.width, v.viewport.height);
            const Eigen::Matrix4f model_view = (v.view * place.model).cast<float>();
            const Eigen::Matrix4f projection = v.projection.cast<float>();
            const Eigen::Vector3f eye = (model_inverse * v.eyePosition().homogeneous()).head<3>().cast<float>();
            glUniformMatrix4fv(program.uniform("u_model_view"), 1, GL_FALSE, model_view.data());  // Eigen is column-major, as GL
            glUniformMatrix4fv(program.uniform("u_projection"), 1, GL_FALSE, projection.data());
            glUniform2f(program.uniform("u_viewport_size"), static_cast<float>(v.viewport.width), static_cast<float>(v.viewport.height));
            glUniform2f(program.uniform("u_viewport_origin"), static_cast<float>(v.viewport.x), static_cast<float>(v.viewport.y));
            glUniform3fv(program.uniform("u_eye_in_model"), 1, eye.data());
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(o.draw_count));
        }
        r.stats.splats_drawn += o.draw_count;
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    glUseProgram(0);
}

void Renderer::render(std::span<const View> views) {
    impl_->stats = {};
    if (views.empty()) return;
    if (impl_->mask) impl_->drawThroughMask(views);
    else impl_->drawLayer(views, Layer::Reconstruction);
}

// Both layers offscreen at the size the views span, the mask's α into a third target, then one
// composite pass per view into the framebuffer that was bound.
void Renderer::Impl::drawThroughMask(std::span<const View> views) {
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    int width = 1, height = 1;
    for (const View& v : views) {
        width = std::max(width, v.viewport.x + v.viewport.width);
        height = std::max(height, v.viewport.y + v.viewport.height);
    }
    for (const auto& [target, layer] : {std::pair{&reconstruction_target, Layer::Reconstruction}, std::pair{&revealed_target, Layer::Revealed}}) {
        target->ensure(width, height);
        target->bindAndClear();
        drawLayer(views, layer);
    }
    mask_target.ensure(width, height);
    mask_target.bindAndClear();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendEquation(GL_MAX);
    glUseProgram(mask_program.id());
    glUniform1i(mask_program.uniform("u_has_texture"), mask->texture ? 1 : 0);
    glUniform1f(mask_program.uniform("u_lambda"), mask->lambda);
    glUniform1i(mask_program.uniform("u_mask_texture"), 0);
    if (mask->texture) glBindTextureUnit(0, mask->texture);
    glBindVertexArray(mask->mesh.vao);
    for (const View& v : views) {
        glViewport(v.viewport.x, v.viewport.y, v.viewport.width, v.viewport.height);
        const Eigen::Matrix4f model_view = (v.view * mask->model).cast<float>(), projection = v.projection.cast<float>();
        glUniformMatrix4fv(mask_program.uniform("u_model_view"), 1, GL_FALSE, model_view.data());
        glUniformMatrix4fv(mask_program.uniform("u_projection"), 1, GL_FALSE, projection.data());
        for (const auto& range : mask->mesh.ranges)
            glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(range.index_count), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(range.first_index * sizeof(std::uint32_t)));
    }
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);

    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);  // the composite's depth replaces what is there
    glDepthMask(GL_TRUE);
    // Premultiplied "over" what the framebuffer holds (a host's background and actors, e.g. VTK's).
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(composite_program.id());
    const GLuint inputs[] = {reconstruction_target.colour, reconstruction_target.depth, revealed_target.colour, revealed_target.depth,
                             mask_target.colour};
    const char* names[] = {"u_reconstruction", "u_reconstruction_depth", "u_revealed", "u_revealed_depth", "u_mask"};
    for (int unit = 0; unit < 5; ++unit) {
        glBindTextureUnit(static_cast<GLuint>(unit), inputs[unit]);
        glUniform1i(composite_program.uniform(names[unit]), unit);
    }
    glBindVertexArray(vao);
    for (const View& v : views) {
        glViewport(v.viewport.x, v.viewport.y, v.viewport.width, v.viewport.height);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    for (int unit = 0; unit < 5; ++unit) glBindTextureUnit(static_cast<GLuint>(unit), 0);
    glDisable(GL_BLEND);
    glDepthFunc(GL_LEQUAL);
    glBindVertexArray(0);
    glUseProgram(0);
}

void Renderer::setLayer(ObjectId id, Layer layer) { impl_->placement(id).layer = layer; }

void Renderer::setMaskLayer(const MaskLayer& layer) {
    if (layer.mesh.faceCount() == 0) throw ParameterError("mask layer: the mesh has no faces");
    if (!(layer.lambda >= 0.0f && layer.lambda <= 1.0f)) throw ParameterError("mask layer: λ must lie in [0, 1]");
    if (!layer.texture.empty() && layer.mesh.uvs.size() != 2 * layer.mesh.vertexCount())
        throw ParameterError("mask layer: a texture needs UVs on every vertex of the mesh");
    if (!layer.model.allFinite()) throw ParameterError("mask layer: the pose is not finite");
    TriangleMesh geometry = layer.mesh;  // one draw range: materials do not matter to the mask
    geometry.face_materials.clear();
    geometry.textures.clear();
    Impl::Mask mask{detail::makeMeshObject(geometry), detail::makeTexture(layer.texture), layer.lambda, layer.model};
    impl_->releaseMask();
    impl_->mask = std::move(mask);
}

void Renderer::setMaskPose(const Eigen::Matrix4d& model_to_world) {
    if (!impl_->mask) throw ParameterError("mask layer: none is set");
    if (!model_to_world.allFinite()) throw ParameterError("mask layer: the pose is not finite");
    impl_->mask->model = model_to_world;
}

void Renderer::clearMaskLayer() { impl_->releaseMask(); }

RenderImage Renderer::renderToImage(const View& view_in, const Eigen::Vector3f& background) {
    View view = view_in;
    view.viewport.x = view.viewport.y = 0;
    return renderToImage(std::span<const View>(&view, 1), view.viewport.width, view.viewport.height, background);
}

RenderImage Renderer::renderToImage(std::span<const View> views, int width, int height, const Eigen::Vector3f& background) {
    if (views.empty()) throw ParameterError("renderer: no view to render");
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw ParameterError("renderer: image size " + std::to_string(width) + "x" + std::to_string(height) + " out of range");
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    impl_->image_target.ensure(width, height);
    impl_->image_target.bindAndClear();
    render(views);
    std::vector<float> pixels(static_cast<std::size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
    std::vector<float> window_depth(static_cast<std::size_t>(width) * height);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, window_depth.data());
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    // Window depth back to eye depth: ndc = 2d - 1 and depth = P23 / (ndc + P22) for a perspective.
    const double p22 = views[0].projection(2, 2), p23 = views[0].projection(2, 3);  // the views' near/far agree

    RenderImage image;
    image.width = width;
    image.height = height;
    image.rgba.resize(pixels.size());
    image.depth.assign(static_cast<std::size_t>(width) * height, std::numeric_limits<float>::infinity());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
            std::uint8_t* out = image.pixel(x, height - 1 - y);
            const float transmittance = 1.0f - p[3];
            for (int c = 0; c < 3; ++c)
                out[c] = static_cast<std::uint8_t>(std::lround(std::clamp(p[c] + transmittance * background[c], 0.0f, 1.0f) * 255.0f));
            out[3] = static_cast<std::uint8_t>(std::lround(std::clamp(p[3], 0.0f, 1.0f) * 255.0f));
            const float d = window_depth[static_cast<std::size_t>(y) * width + x];
            if (d < 1.0f)
                image.depth[static_cast<std::size_t>(height - 1 - y) * width + x] = static_cast<float>(p23 / (2.0 * d - 1.0 + p22));
        }
    return image;
}

const FrameStats& Renderer::lastFrame() const { return impl_->stats; }

bool Renderer::hasGpuSort() const { return impl_->key_program != nullptr; }

void Renderer::setSortBackend(SortBackend backend) {
    if (backend == SortBackend::Gpu && !hasGpuSort()) throw ParameterError("renderer: this OpenGL context has no compute shaders");
    impl_->sort_backend = backend;
    for (auto& [id, o] : impl_->splats) o.sorted_for.setZero();  // re-sort with the new backend
}

}  // namespace mrc::render
