#include "compositor.h"

#include <stdexcept>
#include <string>

namespace mrc::xrsim {

namespace {

constexpr const char* kVertex = R"(#version 430 core
out vec2 uv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);  // one triangle covering the viewport
    uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// mode 0: projection view; 1: quad; 2: the world image (passthrough, or ALPHA_BLEND's background).
constexpr const char* kFragment = R"(#version 430 core
in vec2 uv;
out vec4 colour;
uniform int mode;
uniform vec4 display_fov;      // tan(left), tan(right), tan(down), tan(up) of the display eye
uniform mat3 display_to_layer; // projection: display eye -> layer view; quad: display eye -> quad
uniform vec4 layer_fov;        // projection: the layer view's tangents
uniform vec3 eye_in_quad;      // quad: the eye's position in the quad's frame, m
uniform vec2 quad_size;        // quad: width, height, m
uniform vec4 rect;             // the sub-image in texture coordinates: x, y, width, height
uniform int use_array;
uniform float array_layer;
uniform int source_alpha;
uniform int unpremultiplied;
uniform float opacity;
layout(binding = 0) uniform sampler2D image;
layout(binding = 1) uniform sampler2DArray image_array;
layout(binding = 3) uniform sampler2D world;

vec4 fetch(vec2 st) {
    vec2 t = rect.xy + st * rect.zw;
    return use_array == 1 ? texture(image_array, vec3(t, array_layer)) : texture(image, t);
}

void main() {
    if (mode == 2) {
        colour = vec4(texture(world, uv).rgb, 1.0) * opacity;
        return;
    }
    vec3 d = vec3(mix(display_fov.x, display_fov.y, uv.x), mix(display_fov.z, display_fov.w, uv.y), -1.0);
    vec2 st;
    if (mode == 0) {
        vec3 l = display_to_layer * d;
        if (l.z >= 0.0) discard;
        vec2 t = l.xy / -l.z;
        st = vec2((t.x - layer_fov.x) / (layer_fov.y - layer_fov.x), (t.y - layer_fov.z) / (layer_fov.w - layer_fov.z));
    } else {
        vec3 q = display_to_layer * d;
        if (abs(q.z) < 1e-9) discard;
        float s = -eye_in_quad.z / q.z;
        if (s <= 0.0) discard;
        vec3 p = eye_in_quad + s * q;
        st = p.xy / quad_size + 0.5;
    }
    if (any(lessThan(st, vec2(0.0))) || any(greaterThan(st, vec2(1.0)))) discard;
    vec4 c = fetch(st);
    if (source_alpha == 0) c.a = 1.0;
    if (unpremultiplied == 1) c.rgb *= c.a;
    colour = c;
}
)";

GLuint compile(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw std::runtime_error(std::string("compositor shader: ") + log);
    }
    return shader;
}

void makeTarget(GLenum format, std::uint32_t w, std::uint32_t h, GLuint& texture, GLuint& fbo) {
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexStorage2D(GL_TEXTURE_2D, 1, format, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("compositor: an eye target is incomplete");
}

Eigen::Matrix3f toFloat(const Eigen::Matrix3d& m) { return m.cast<float>(); }

}  // namespace

Compositor::Compositor(std::uint32_t eye_width, std::uint32_t eye_height) : width_(eye_width), height_(eye_height) {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragment);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("compositor: the program does not link");
    // Looked up once: the per-layer draws set them every frame.
    for (auto [location, name] : {
          std::pair{&u_.mode, "mode"}, std::pair{&u_.opacity, "opacity"},
          std::pair{&u_.display_to_layer, "display_to_layer"}, std::pair{&u_.layer_fov, "layer_fov"},
          std::pair{&u_.eye_in_quad, "eye_in_quad"}, std::pair{&u_.quad_size, "quad_size"}, std::pair{&u_.rect, "rect"},
          std::pair{&u_.use_array, "use_array"}, std::pair{&u_.array_layer, "array_layer"},
          std::pair{&u_.source_alpha, "source_alpha"}, std::pair{&u_.unpremultiplied, "unpremultiplied"},
          std::pair{&u_.display_fov, "display_fov"}})
        *location = glGetUniformLocation(program_, name);
    glGenVertexArrays(1, &vao_);
    for (int eye : {0, 1}) {
        makeTarget(GL_SRGB8_ALPHA8, width_, height_, output_[eye], output_fbo_[eye]);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Compositor::~Compositor() {
    glDeleteProgram(program_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteFramebuffers(2, output_fbo_.data());
    glDeleteTextures(2, output_.data());
}

void Compositor::drawLayer(const CompositeLayer& layer, int eye, const EyeView& view, const std::array<GLuint, 2>& world) {
    if (layer.type == CompositeLayer::Type::Passthrough) {
        if (!world[eye]) return;
        glUniform1i(u_.mode, 2);
        glUniform1f(u_.opacity, layer.opacity);
        glBindTextureUnit(3, world[eye]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        return;
    }
    const LayerSource& source = layer.type == CompositeLayer::Type::Projection ? layer.views[eye] : layer.quad;
    if (layer.type == CompositeLayer::Type::Quad &&
        ((layer.visibility == XR_EYE_VISIBILITY_LEFT && eye != 0) || (layer.visibility == XR_EYE_VISIBILITY_RIGHT && eye != 1)))
        return;
    if (source.fence) glWaitSync(source.fence, 0, GL_TIMEOUT_IGNORED);
    const Eigen::Matrix3d eye_rotation = view.eye_in_stage.rotation();
    if (layer.type == CompositeLayer::Type::Projection) {
        const Eigen::Matrix3d to_layer = layer.view_orientation[eye].toRotationMatrix().transpose() * eye_rotation;
        glUniform1i(u_.mode, 0);
        const Eigen::Matrix3f m = toFloat(to_layer);
        glUniformMatrix3fv(u_.display_to_layer, 1, GL_FALSE, m.data());
        const XrFovf& f = layer.view_fov[eye];
        glUniform4f(u_.layer_fov, std::tan(f.angleLeft), std::tan(f.angleRight), std::tan(f.angleDown), std::tan(f.angleUp));
    } else {
        const Eigen::Isometry3d quad_inverse = layer.quad_in_stage.inverse();
        const Eigen::Matrix3f m = toFloat(quad_inverse.rotation() * eye_rotation);
        const Eigen::Vector3f o = (quad_inverse * view.eye_in_stage.translation()).cast<float>();
        glUniform1i(u_.mode, 1);
        glUniformMatrix3fv(u_.display_to_layer, 1, GL_FALSE, m.data());
        glUniform3f(u_.eye_in_quad, o.x(), o.y(), o.z());
        glUniform2f(u_.quad_size, layer.quad_size.width, layer.quad_size.height);
    }
    const float w = static_cast<float>(source.width), h = static_cast<float>(source.height);
    glUniform4f(u_.rect, source.rect.offset.x / w, source.rect.offset.y / h, source.rect.extent.width / w,
                source.rect.extent.height / h);
    const bool array = source.target == GL_TEXTURE_2D_ARRAY;
    glUniform1i(u_.use_array, array ? 1 : 0);
    glUniform1f(u_.array_layer, static_cast<float>(source.array_index));
    glBindTextureUnit(array ? 1 : 0, source.texture);
    glUniform1i(u_.source_alpha, (layer.flags & XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT) ? 1 : 0);
    glUniform1i(u_.unpremultiplied, (layer.flags & XR_COMPOSITION_LAYER_UNPREMULTIPLIED_ALPHA_BIT) ? 1 : 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Compositor::composite(const std::vector<CompositeLayer>& layers, const std::array<EyeView, 2>& eyes,
                           XrEnvironmentBlendMode blend_mode, const std::array<GLuint, 2>& world) {
    glUseProgram(program_);
    glBindVertexArray(vao_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glViewport(0, 0, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_));
    for (int eye : {0, 1}) {
        const XrFovf& f = eyes[eye].fov;
        glUniform4f(u_.display_fov, std::tan(f.angleLeft), std::tan(f.angleRight),
                    std::tan(f.angleDown), std::tan(f.angleUp));
        glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_[eye]);
        // Blending into an sRGB target with GL_FRAMEBUFFER_SRGB decodes, blends in linear light and
        // encodes (GL 4.5, 17.3.6.1), so the painter's algorithm runs on linear values without an
        // intermediate float target and a resolve pass: one pass per layer.
        glEnable(GL_FRAMEBUFFER_SRGB);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glClearColor(0.f, 0.f, 0.f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // what the displays show is opaque
        glDisable(GL_BLEND);
        if (blend_mode == XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND && world[eye]) {
            // ALPHA_BLEND: the layers over the real world, colour + (1 - alpha) * world.
            glUniform1i(u_.mode, 2);
            glUniform1f(u_.opacity, 1.f);
            glBindTextureUnit(3, world[eye]);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied "over"
        for (const CompositeLayer& layer : layers) drawLayer(layer, eye, eyes[eye], world);
        glDisable(GL_BLEND);
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    glUseProgram(0);
    for (GLuint unit = 0; unit < 4; ++unit) glBindTextureUnit(unit, 0);
    glFlush();
}

std::vector<std::uint8_t> Compositor::readEye(int eye) const {
    std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width_) * height_ * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, output_fbo_[eye]);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_), GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    std::vector<std::uint8_t> top_down(bottom_up.size());
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (std::uint32_t y = 0; y < height_; ++y)
        std::copy_n(&bottom_up[(height_ - 1 - y) * row], row, &top_down[y * row]);
    return top_down;
}

}  // namespace mrc::xrsim
