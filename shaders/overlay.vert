#version 330 core
// Screen-space overlays (the colour bar), positions in normalized device coordinates.
layout(location = 0) in vec2 position;
layout(location = 2) in vec3 color;
out vec3 v_color;

void main() {
    v_color = color;
    gl_Position = vec4(position, 0.0, 1.0);
}
