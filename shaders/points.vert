#version 330 core
// Sample points as screen-space disks, nudged toward the eye so the surface
// they sit on does not hide them; smaller, then faded, where the points lie
// only a few pixels apart (see kFadeFullPixels in render/scene.h).
layout(location = 0) in vec3 position;
layout(location = 2) in vec3 color;

uniform mat4 view;
uniform mat4 projection;
uniform float point_size;       // pixels
uniform float eye_offset;       // world units toward the eye
uniform float spacing;          // world units between neighbouring points; 0: never faded
uniform float pixels_per_unit;  // on screen at distance 1 from the eye
uniform vec2 fade_pixels;       // (gone, full)

out vec3 v_color;
out float v_alpha;

void main() {
    vec4 p = view * vec4(position, 1.0);
    float apart = spacing * pixels_per_unit / max(-p.z, 1e-9);
    bool fades = spacing > 0.0;
    v_alpha = fades ? smoothstep(fade_pixels.x, fade_pixels.y, apart) : 1.0;
    p.xyz += normalize(-p.xyz) * eye_offset;
    v_color = color;
    gl_Position = projection * p;
    gl_PointSize = fades ? clamp(0.5 * apart, min(1.0, point_size), point_size) : point_size;
}
