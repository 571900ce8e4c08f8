#version 330 core
// A disk shaded like a small sphere.
in vec3 v_color;
in float v_alpha;
out vec4 frag_color;

void main() {
    vec2 d = 2.0 * gl_PointCoord - 1.0;
    float r2 = dot(d, d);
    if (r2 > 1.0 || v_alpha <= 0.0) discard;
    float shade = sqrt(1.0 - r2);
    frag_color = vec4(v_color * (0.35 + 0.65 * shade), v_alpha);
}
