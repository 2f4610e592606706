#include "gl_program.h"

#include "mrc/render/shaders.h"
#include "mrc/util/error.h"

namespace mrc::render::detail {
namespace {

GLuint compile(GLenum type, const char* source, const std::string& name) {
    const GLuint shader = glCreateShader(type);
    const char* parts[] = {"#version 450 core\n", shaders::kCommon, "\n#line 1\n", source};
    glShaderSource(shader, 4, parts, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        const char* stage = type == GL_VERTEX_SHADER ? " vertex" : type == GL_FRAGMENT_SHADER ? " fragment" : " compute";
        throw Error("renderer: the " + name + stage + " shader does not compile: " + log);
    }
    return shader;
}

// Links the compiled stages (deleting them) into id_, or throws with the log.
GLuint link(std::initializer_list<GLuint> stages, const std::string& name) {
    const GLuint program = glCreateProgram();
    for (GLuint s : stages) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : stages) glDeleteShader(s);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        glDeleteProgram(program);
        throw Error("renderer: the " + name + " program does not link: " + log);
    }
    return program;
}

}  // namespace

GlProgram::GlProgram(const char* vertex_source, const char* fragment_source, const std::string& name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, name);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment_source, name);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    id_ = link({vs, fs}, name);
}

GlProgram::GlProgram(const char* compute_source, const std::string& name) {
    id_ = link({compile(GL_COMPUTE_SHADER, compute_source, name)}, name);
}

GlProgram::~GlProgram() { glDeleteProgram(id_); }

GLint GlProgram::uniform(const char* name) {
    auto it = uniforms_.find(name);
    if (it == uniforms_.end()) it = uniforms_.emplace(name, glGetUniformLocation(id_, name)).first;
    return it->second;
}

}  // namespace mrc::render::detail
