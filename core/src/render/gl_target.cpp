#include "gl_target.h"

#include "mrc/util/error.h"

namespace mrc::render::detail {

void OffscreenTarget::ensure(int new_width, int new_height) {
    if (fbo && new_width == width && new_height == height) return;
    release();
    glCreateTextures(GL_TEXTURE_2D, 1, &colour);
    glTextureStorage2D(colour, 1, colour_format, new_width, new_height);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, colour, 0);
    if (with_depth) {
        glCreateTextures(GL_TEXTURE_2D, 1, &depth);
        glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, new_width, new_height);
        glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
    }
    if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error("renderer: an offscreen framebuffer is incomplete");
    width = new_width;
    height = new_height;
}

void OffscreenTarget::bindAndClear() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | (with_depth ? GL_DEPTH_BUFFER_BIT : 0));
}

void OffscreenTarget::release() {
    if (!fbo) return;
    glDeleteFramebuffers(1, &fbo);
    const GLuint textures[] = {colour, depth};
    glDeleteTextures(with_depth ? 2 : 1, textures);
    fbo = colour = depth = 0;
    width = height = 0;
}

}  // namespace mrc::render::detail
