#version 330 core
// Cell boundaries and wireframe, nudged toward the eye.
layout(location = 0) in vec3 position;

uniform mat4 view;
uniform mat4 projection;
uniform float eye_offset;

void main() {
    vec4 p = view * vec4(position, 1.0);
    p.xyz += normalize(-p.xyz) * eye_offset;
    gl_Position = projection * p;
}
