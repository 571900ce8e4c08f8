#version 330 core
uniform vec3 line_color;
in float v_alpha;
out vec4 frag_color;

void main() {
    if (v_alpha <= 0.0) discard;
    frag_color = vec4(line_color, v_alpha);
}
