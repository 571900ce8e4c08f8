#pragma once
// A linked vertex + fragment program built from the embedded shader files.
#include <string>

#include "render/gl.h"

namespace ccbn::render {

class ShaderProgram {
public:
    /// Compiles "<name>.vert" and "<name>.frag". \throw GLError with the log.
    explicit ShaderProgram(const std::string& name);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

private:
    GLuint program_ = 0;
};

}  // namespace ccbn::render
