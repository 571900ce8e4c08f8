#version 330 core
// Headlight shading, two-sided so open surfaces read from both sides.
in vec3 v_normal;
in vec3 v_color;
in vec3 v_view_position;

out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(-v_view_position);
    float diffuse = abs(dot(n, to_eye));
    float specular = pow(diffuse, 48.0);
    frag_color = vec4(v_color * (0.3 + 0.7 * diffuse) + vec3(0.12 * specular), 1.0);
}
