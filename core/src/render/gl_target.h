// An offscreen framebuffer: one colour texture (RGBA32F, or R32F for the mask) and optionally a
// 32-bit float depth texture, resized on demand.
#pragma once

#include <epoxy/gl.h>

namespace mrc::render::detail {

struct OffscreenTarget {
    GLenum colour_format = GL_RGBA32F;
    bool with_depth = true;
    GLuint fbo = 0, colour = 0, depth = 0;
    int width = 0, height = 0;

    void ensure(int new_width, int new_height);  // throws Error when incomplete
    void bindAndClear() const;                   // colour 0, depth 1
    void release();
};

}  // namespace mrc::render::detail
