// A linked GLSL program with a cache of uniform locations; sources get the #version line and the
// shared common.glsl prepended.
#pragma once

#include <epoxy/gl.h>

#include <map>
#include <string>

namespace mrc::render::detail {

class GlProgram {
public:
    GlProgram(const char* vertex_source, const char* fragment_source, const std::string& name);  // throws Error with the log
    GlProgram(const char* compute_source, const std::string& name);                             // a compute program
    ~GlProgram();
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    GLuint id() const { return id_; }
    GLint uniform(const char* name);

private:
    GLuint id_ = 0;
    std::map<std::string, GLint> uniforms_;
};

}  // namespace mrc::render::detail
