#version 330 core
// The shaded surface (mesh or cell pieces), coloured per vertex.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;

uniform mat4 view;
uniform mat4 projection;

out vec3 v_normal;
out vec3 v_color;
out vec3 v_view_position;

void main() {
    vec4 p = view * vec4(position, 1.0);
    v_view_position = p.xyz;
    v_normal = mat3(view) * normal;
    v_color = color;
    gl_Position = projection * p;
}
