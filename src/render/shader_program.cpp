#include "render/shader_program.h"

#include <vector>

#include "render/embedded_shaders.h"

namespace ccbn::render {
namespace {

GLuint compile(GLenum kind, const std::string& file) {
    auto it = embedded_shaders().find(file);
    if (it == embedded_shaders().end()) throw GLError("shader " + file + " is not embedded");
    GLuint shader = glCreateShader(kind);
    const char* source = it->second.c_str();
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw GLError("shader " + file + " does not compile: " + log);
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name) {
    GLuint vertex = compile(GL_VERTEX_SHADER, name + ".vert");
    GLuint fragment = compile(GL_FRAGMENT_SHADER, name + ".frag");
    program_ = glCreateProgram();
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(program_, sizeof log, nullptr, log);
        glDeleteProgram(program_);  // the destructor does not run for a throwing constructor
        throw GLError("program " + name + " does not link: " + log);
    }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

}  // namespace ccbn::render
