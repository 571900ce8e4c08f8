#version 330 core
// Sample points as screen-space disks, nudged toward the eye so the surface
// they sit on does not hide them.
layout(location = 0) in vec3 position;
layout(location = 2) in vec3 color;

uniform mat4 view;
uniform mat4 projection;
uniform float point_size;   // pixels
uniform float eye_offset;   // world units toward the eye

out vec3 v_color;

void main() {
    vec4 p = view * vec4(position, 1.0);
    p.xyz += normalize(-p.xyz) * eye_offset;
    v_color = color;
    gl_Position = projection * p;
    gl_PointSize = point_size;
}
