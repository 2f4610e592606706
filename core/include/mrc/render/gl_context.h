// A headless OpenGL 4.5 core context through EGL (Mesa's surfaceless platform, so llvmpipe works
// without an X server): for tests, the CLI's `render` and reports. The studio and the headset
// bring their own contexts.
#pragma once

#include <memory>
#include <string>

namespace mrc::render {

class HeadlessGlContext {
public:
    HeadlessGlContext();  // creates and makes current; throws mrc::Error saying what is missing
    ~HeadlessGlContext();
    HeadlessGlContext(const HeadlessGlContext&) = delete;
    HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;

    void makeCurrent();
    std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mrc::render
